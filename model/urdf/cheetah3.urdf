<?xml version="1.0"?>
<!--
  footfall: a Cheetah 3-like quadruped, written for this project from published numbers
  (MIT Cheetah-Software's Cheetah 3 model builder, the Cheetah 3 papers, Bledt et al. ICRA
  2018). Every number below says where it comes from.

  Frames and names
  - Root link `trunk` is free-floating (no `world` link). Trunk frame: x forward, y left, z up,
    origin at the centre of the body box.
  - Legs FR (front right, +x -y), FL (+x +y), RR (rear right, -x -y), RL (-x +y). Per leg:
    trunk -L_abad_joint-> L_abad -L_hip_joint-> L_thigh -L_knee_joint-> L_shank
    -L_foot_fixed-> L_foot. Every link frame is parallel to the trunk frame at zero joint angles
    (MIT's hip/knee link frames are turned pi about z; that turn is undone here, see below).
  - The foot point is the L_foot origin, which is also the centre of its 2 cm collision sphere.

  Sign convention
  - At zero joint angles every leg points straight down (foot 0.687 m below its hip).
  - ab/ad: rotation about +x of the trunk. Hip and knee: rotation about +y; a positive angle
    moves the foot backward (-x).  NOTE: MIT's hip/knee axes are -y in the body frame (their
    link frames are turned pi about z), so MIT's angles have the opposite sign for hip/knee.
  - Nominal stand pose (abad, hip, knee) = (0, -0.8, 1.6) rad: knee 0.245 m ahead of and 0.238 m
    below the hip, foot 0.002 m behind and 0.479 m below the hip. With the trunk level the foot
    points sit at (+-0.298 | -0.302, +-0.173, -0.479) m in the trunk frame (front | rear): trunk
    origin about 0.479 m above the foot points, 0.499 m above flat ground (sphere radius 0.02).

  Mass properties
  - trunk: uniform box 0.600 x 0.256 x 0.200 m holding the 26.6 kg body minus the four ab/ad
    rotors (26.6 - 4 x 0.49999 = 24.60004 kg): the rotors are their own elements now (below);
    the body + ab/ad rotors stay 26.6 kg as before.
  - Leg links from MIT's (m, h = m c, inertia about the link frame origin, MIT link frame):
        c = h / m,   I_com = I_origin - m (|c|^2 I3 - c c^T)
    then, for the thigh and shank, the pi-about-z turn undone (x, y of c negated; Ixz, Iyz
    negated). Right legs mirror y (c_y, Ixy, Iyz negated). URDF <inertial>: COM in the link
    frame, inertia about the COM in axes parallel to the link frame. The links are bare (the
    0.5 kg rotor point masses an earlier version lumped into L_abad and L_thigh are gone).
  - Every I_com was checked positive definite with principal moments satisfying the triangle
    inequality. MIT's bare link inertias are nearly planar (triangle margins about 1e-7 kg m^2),
    so the numbers carry 9 digits.
  - Totals: trunk 24.60004 kg; per leg 1.6453 (abad) + 1.0712 (thigh) + 0.90194 (shank) + rotors
    0.49999 (ab/ad) + 0.54050 (hip) + 0.53987 (knee) = 5.1988 kg; robot 45.39524 kg (papers:
    about 45 kg).
  - L_foot has no <inertial>: it is a massless marker merged into the shank.

  Drives (footfall's URDF extension, model/include/footfall/model/robot_description.hpp)
  - One standard <transmission> (transmission_interface/SimpleTransmission) per joint at the
    end of the file: <mechanicalReduction> = gear ratio (ab/ad 7.667, hip 7.667, knee 8.846,
    cheetah3.md), a <footfall:rotor> with the rotor's carrier link, frame, spin axis and mass
    properties, and a <footfall:motor> with the motor constants. Chosen because the gear ratio
    belongs in the standard element, and a rotor needs full mass properties and a location
    (its gyroscopic coupling and its mass on the carrier), which a single reflected-inertia
    number cannot carry.
  - Rotors (cheetah3.md, MIT's model builder): ab/ad rotor in the body on the ab/ad axis, hip
    rotor on L_abad at the hip axis, knee rotor on L_thigh at the hip axis (the thigh origin);
    each turns gear ratio x the joint angle about the joint's own axis direction. Mass
    properties converted from MIT's format exactly like the links (hip and knee rotor frames
    carry MIT's pi-about-z turn like the hip and knee links). Reflected inertia
    I_spin N^2: ab/ad 9.91e-4 x 7.667^2 = 0.058, hip 1.015e-3 x 7.667^2 = 0.060,
    knee 8.69e-4 x 8.846^2 = 0.068 kg m^2.
  - Motors: MIT's simulator actuator model (cheetah3.md): torque constant 0.266 N m/A, winding
    resistance 0.45 ohm, max motor torque 27.2 N m, battery 65 V.

  Joints
  - effort = max motor torque 27.2 N m x gear ratio (cheetah3.md): ab/ad and hip
    27.2 x 7.667 = 208.542 N m, knee 27.2 x 8.846 = 240.611 N m.
  - velocity = no-load speed bound, battery voltage / torque constant (in SI the back-EMF
    constant equals Kt): 65 V / 0.266 N m/A = 244.4 rad/s at the motor, divided by the gear
    ratio: 31.9 rad/s (ab/ad, hip), 27.6 rad/s (knee). An upper bound, not a measured figure.
    (MIT's actuator model, with back-EMF 2 K_t N qd, reaches zero torque already at
    65 / (2 x 0.266 x N) = 15.9 rad/s (ab/ad, hip), 13.8 rad/s (knee); the <limit> is not used
    by the dynamics.)
  - position limits: not in cheetah3.md; assumed plausible values for Cheetah 3's range:
    ab/ad [-1.0, 1.0] rad, hip [-2.6, 2.6] rad, knee [-0.1, 2.6] rad (0 = straight leg lies
    inside the range with 0.1 rad to spare, so a straight-knee pose does not sit on the stop).
  - <dynamics damping="0.1" friction="1.0"/>: MIT's simulator joint damping 0.1 N m s/rad and
    dry friction 1 N m (cheetah3.md).
-->
<robot name="cheetah3" xmlns:footfall="https://footfall.invalid/urdf">

  <link name="trunk">
    <!-- uniform box 0.600 x 0.256 x 0.200 m (cheetah3.md, Geometry): the 26.6 kg body minus the four
         ab/ad rotors (4 x 0.49999 kg), which are their own elements (transmissions below) and which
         the 26.6 kg was taken to include; COM at the box centre = trunk origin; m/12 (b^2 + c^2) etc. -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="24.60004"/>
      <inertia ixx="0.216349152" ixy="0" ixz="0" iyy="0.820001333" iyz="0" izz="0.872350218"/>
    </inertial>
    <visual>
      <geometry><box size="0.600 0.256 0.200"/></geometry>
    </visual>
  </link>
  <!-- ============================== leg FR (front right) ============================== -->
  <joint name="FR_abad_joint" type="revolute">
    <!-- ab/ad joint at (+-0.300, +-0.128, 0) m in the body frame (cheetah3.md, Geometry) -->
    <origin xyz="0.3 -0.128 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="FR_abad"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FR_abad">
    <inertial>
      <!-- ab/ad link 1.6453 kg (cheetah3.md; the hip rotor is its own element, see the transmissions); right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="0 -0.0638606941 -0.00440533641" rpy="0 0 0"/>
      <mass value="1.6453"/>
      <inertia ixx="0.000130026552" ixy="-0" ixz="0" iyy="0.000239569681" iyz="8.34869689e-06" izz="0.000110956871"/>
    </inertial>
  </link>

  <joint name="FR_hip_joint" type="revolute">
    <!-- hip joint (0, +-0.045, 0) m outward from the ab/ad joint (cheetah3.md) -->
    <origin xyz="0 -0.045 0" rpy="0 0 0"/>
    <parent link="FR_abad"/>
    <child link="FR_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FR_thigh">
    <inertial>
      <!-- thigh (hip link) 1.0712 kg (cheetah3.md; the knee rotor is its own element); MIT frame's pi-about-z turn undone; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="0.000706123973 -0.0296910007 -0.097787528" rpy="0 0 0"/>
      <mass value="1.0712"/>
      <inertia ixx="0.00902243416" ixy="0.000389191727" ixz="-0.00129126649" iyy="0.00832522233" iyz="0.00323960233" izz="0.00217054361"/>
    </inertial>
  </link>

  <joint name="FR_knee_joint" type="revolute">
    <!-- knee joint (0, 0, -0.342) m below the hip (cheetah3.md) -->
    <origin xyz="0 0 -0.342" rpy="0 0 0"/>
    <parent link="FR_thigh"/>
    <child link="FR_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.6" effort="240.611" velocity="27.6"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FR_shank">
    <inertial>
      <!-- shank (knee link) 0.90194 kg, foot included; MIT frame's pi-about-z turn undone; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="-0.0245681531 0.00401722953 -0.0489156707" rpy="0 0 0"/>
      <mass value="0.90194"/>
      <inertia ixx="0.0205233339" ixy="-0.00136361779" ixz="0.00327862235" iyy="0.0244404838" iyz="-0.00050103615" izz="0.00500773867"/>
    </inertial>
  </link>

  <joint name="FR_foot_fixed" type="fixed">
    <!-- foot point (0, 0, -0.345) m below the knee (cheetah3.md; leg length 0.342 + 0.345 = 0.687 m) -->
    <origin xyz="0 0 -0.345" rpy="0 0 0"/>
    <parent link="FR_shank"/>
    <child link="FR_foot"/>
  </joint>
  <link name="FR_foot">
    <!-- massless marker, no inertial: MIT gives no separate foot body, its knee-link (shank) mass properties stand for the whole lower leg -->
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <!-- ============================== leg FL (front left) ============================== -->
  <joint name="FL_abad_joint" type="revolute">
    <!-- ab/ad joint at (+-0.300, +-0.128, 0) m in the body frame (cheetah3.md, Geometry) -->
    <origin xyz="0.3 0.128 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="FL_abad"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FL_abad">
    <inertial>
      <!-- ab/ad link 1.6453 kg (cheetah3.md; the hip rotor is its own element, see the transmissions); left leg: MIT's values as given -->
      <origin xyz="0 0.0638606941 -0.00440533641" rpy="0 0 0"/>
      <mass value="1.6453"/>
      <inertia ixx="0.000130026552" ixy="0" ixz="0" iyy="0.000239569681" iyz="-8.34869689e-06" izz="0.000110956871"/>
    </inertial>
  </link>

  <joint name="FL_hip_joint" type="revolute">
    <!-- hip joint (0, +-0.045, 0) m outward from the ab/ad joint (cheetah3.md) -->
    <origin xyz="0 0.045 0" rpy="0 0 0"/>
    <parent link="FL_abad"/>
    <child link="FL_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FL_thigh">
    <inertial>
      <!-- thigh (hip link) 1.0712 kg (cheetah3.md; the knee rotor is its own element); MIT frame's pi-about-z turn undone; left leg: MIT's values as given -->
      <origin xyz="0.000706123973 0.0296910007 -0.097787528" rpy="0 0 0"/>
      <mass value="1.0712"/>
      <inertia ixx="0.00902243416" ixy="-0.000389191727" ixz="-0.00129126649" iyy="0.00832522233" iyz="-0.00323960233" izz="0.00217054361"/>
    </inertial>
  </link>

  <joint name="FL_knee_joint" type="revolute">
    <!-- knee joint (0, 0, -0.342) m below the hip (cheetah3.md) -->
    <origin xyz="0 0 -0.342" rpy="0 0 0"/>
    <parent link="FL_thigh"/>
    <child link="FL_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.6" effort="240.611" velocity="27.6"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FL_shank">
    <inertial>
      <!-- shank (knee link) 0.90194 kg, foot included; MIT frame's pi-about-z turn undone; left leg: MIT's values as given -->
      <origin xyz="-0.0245681531 -0.00401722953 -0.0489156707" rpy="0 0 0"/>
      <mass value="0.90194"/>
      <inertia ixx="0.0205233339" ixy="0.00136361779" ixz="0.00327862235" iyy="0.0244404838" iyz="0.00050103615" izz="0.00500773867"/>
    </inertial>
  </link>

  <joint name="FL_foot_fixed" type="fixed">
    <!-- foot point (0, 0, -0.345) m below the knee (cheetah3.md; leg length 0.342 + 0.345 = 0.687 m) -->
    <origin xyz="0 0 -0.345" rpy="0 0 0"/>
    <parent link="FL_shank"/>
    <child link="FL_foot"/>
  </joint>
  <link name="FL_foot">
    <!-- massless marker, no inertial: MIT gives no separate foot body, its knee-link (shank) mass properties stand for the whole lower leg -->
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <!-- ============================== leg RR (rear (hind) right) ============================== -->
  <joint name="RR_abad_joint" type="revolute">
    <!-- ab/ad joint at (+-0.300, +-0.128, 0) m in the body frame (cheetah3.md, Geometry) -->
    <origin xyz="-0.3 -0.128 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="RR_abad"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RR_abad">
    <inertial>
      <!-- ab/ad link 1.6453 kg (cheetah3.md; the hip rotor is its own element, see the transmissions); right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="0 -0.0638606941 -0.00440533641" rpy="0 0 0"/>
      <mass value="1.6453"/>
      <inertia ixx="0.000130026552" ixy="-0" ixz="0" iyy="0.000239569681" iyz="8.34869689e-06" izz="0.000110956871"/>
    </inertial>
  </link>

  <joint name="RR_hip_joint" type="revolute">
    <!-- hip joint (0, +-0.045, 0) m outward from the ab/ad joint (cheetah3.md) -->
    <origin xyz="0 -0.045 0" rpy="0 0 0"/>
    <parent link="RR_abad"/>
    <child link="RR_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RR_thigh">
    <inertial>
      <!-- thigh (hip link) 1.0712 kg (cheetah3.md; the knee rotor is its own element); MIT frame's pi-about-z turn undone; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="0.000706123973 -0.0296910007 -0.097787528" rpy="0 0 0"/>
      <mass value="1.0712"/>
      <inertia ixx="0.00902243416" ixy="0.000389191727" ixz="-0.00129126649" iyy="0.00832522233" iyz="0.00323960233" izz="0.00217054361"/>
    </inertial>
  </link>

  <joint name="RR_knee_joint" type="revolute">
    <!-- knee joint (0, 0, -0.342) m below the hip (cheetah3.md) -->
    <origin xyz="0 0 -0.342" rpy="0 0 0"/>
    <parent link="RR_thigh"/>
    <child link="RR_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.6" effort="240.611" velocity="27.6"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RR_shank">
    <inertial>
      <!-- shank (knee link) 0.90194 kg, foot included; MIT frame's pi-about-z turn undone; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="-0.0245681531 0.00401722953 -0.0489156707" rpy="0 0 0"/>
      <mass value="0.90194"/>
      <inertia ixx="0.0205233339" ixy="-0.00136361779" ixz="0.00327862235" iyy="0.0244404838" iyz="-0.00050103615" izz="0.00500773867"/>
    </inertial>
  </link>

  <joint name="RR_foot_fixed" type="fixed">
    <!-- foot point (0, 0, -0.345) m below the knee (cheetah3.md; leg length 0.342 + 0.345 = 0.687 m) -->
    <origin xyz="0 0 -0.345" rpy="0 0 0"/>
    <parent link="RR_shank"/>
    <child link="RR_foot"/>
  </joint>
  <link name="RR_foot">
    <!-- massless marker, no inertial: MIT gives no separate foot body, its knee-link (shank) mass properties stand for the whole lower leg -->
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <!-- ============================== leg RL (rear (hind) left) ============================== -->
  <joint name="RL_abad_joint" type="revolute">
    <!-- ab/ad joint at (+-0.300, +-0.128, 0) m in the body frame (cheetah3.md, Geometry) -->
    <origin xyz="-0.3 0.128 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="RL_abad"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RL_abad">
    <inertial>
      <!-- ab/ad link 1.6453 kg (cheetah3.md; the hip rotor is its own element, see the transmissions); left leg: MIT's values as given -->
      <origin xyz="0 0.0638606941 -0.00440533641" rpy="0 0 0"/>
      <mass value="1.6453"/>
      <inertia ixx="0.000130026552" ixy="0" ixz="0" iyy="0.000239569681" iyz="-8.34869689e-06" izz="0.000110956871"/>
    </inertial>
  </link>

  <joint name="RL_hip_joint" type="revolute">
    <!-- hip joint (0, +-0.045, 0) m outward from the ab/ad joint (cheetah3.md) -->
    <origin xyz="0 0.045 0" rpy="0 0 0"/>
    <parent link="RL_abad"/>
    <child link="RL_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RL_thigh">
    <inertial>
      <!-- thigh (hip link) 1.0712 kg (cheetah3.md; the knee rotor is its own element); MIT frame's pi-about-z turn undone; left leg: MIT's values as given -->
      <origin xyz="0.000706123973 0.0296910007 -0.097787528" rpy="0 0 0"/>
      <mass value="1.0712"/>
      <inertia ixx="0.00902243416" ixy="-0.000389191727" ixz="-0.00129126649" iyy="0.00832522233" iyz="-0.00323960233" izz="0.00217054361"/>
    </inertial>
  </link>

  <joint name="RL_knee_joint" type="revolute">
    <!-- knee joint (0, 0, -0.342) m below the hip (cheetah3.md) -->
    <origin xyz="0 0 -0.342" rpy="0 0 0"/>
    <parent link="RL_thigh"/>
    <child link="RL_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.6" effort="240.611" velocity="27.6"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RL_shank">
    <inertial>
      <!-- shank (knee link) 0.90194 kg, foot included; MIT frame's pi-about-z turn undone; left leg: MIT's values as given -->
      <origin xyz="-0.0245681531 -0.00401722953 -0.0489156707" rpy="0 0 0"/>
      <mass value="0.90194"/>
      <inertia ixx="0.0205233339" ixy="0.00136361779" ixz="0.00327862235" iyy="0.0244404838" iyz="0.00050103615" izz="0.00500773867"/>
    </inertial>
  </link>

  <joint name="RL_foot_fixed" type="fixed">
    <!-- foot point (0, 0, -0.345) m below the knee (cheetah3.md; leg length 0.342 + 0.345 = 0.687 m) -->
    <origin xyz="0 0 -0.345" rpy="0 0 0"/>
    <parent link="RL_shank"/>
    <child link="RL_foot"/>
  </joint>
  <link name="RL_foot">
    <!-- massless marker, no inertial: MIT gives no separate foot body, its knee-link (shank) mass properties stand for the whole lower leg -->
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <!-- ======================= drives: transmissions, rotors, motors ======================= -->
  <transmission name="FR_abad_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FR_abad_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FR_abad_motor">
      <!-- gear ratio 7.667 (cheetah3.md, abad); the rotor turns 7.667 x faster than the joint -->
      <mechanicalReduction>7.667</mechanicalReduction>
      <footfall:rotor link="trunk">
        <!-- ab/ad rotor in the body (cheetah3.md), placed on the ab/ad axis at the ab/ad joint (MIT's model builder puts it at (0, -bodyWidth/2, 0), flagged there as a bug; only the mass distribution depends on where along the axis it sits) -->
        <origin xyz="0.3 -0.128 0" rpy="0 0 0"/>
        <axis xyz="1 0 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
          <origin xyz="0 -0.00395367907 -0.000736294726" rpy="0 0 0"/>
          <mass value="0.49999"/>
          <inertia ixx="0.000982743308" ixy="-0" ixz="0" iyy="0.00049531894" iyz="1.42017441e-06" izz="0.000487804367"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="FR_hip_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FR_hip_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FR_hip_motor">
      <!-- gear ratio 7.667 (cheetah3.md, hip); the rotor turns 7.667 x faster than the joint -->
      <mechanicalReduction>7.667</mechanicalReduction>
      <footfall:rotor link="FR_abad">
        <!-- hip rotor on the ab/ad link at the hip axis (cheetah3.md), i.e. at the hip joint origin -->
        <origin xyz="0 -0.045 0" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
          <origin xyz="0.00585476411 -0.0125380204 0.00132444033" rpy="0 0 0"/>
          <mass value="0.5405"/>
          <inertia ixx="0.00034931423" ixy="-0.000170376565" ixz="0.000219591191" iyy="0.000995894485" iyz="-3.99464672e-05" izz="0.000809184943"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="FR_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FR_knee_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FR_knee_motor">
      <!-- gear ratio 8.846 (cheetah3.md, knee); the rotor turns 8.846 x faster than the joint -->
      <mechanicalReduction>8.846</mechanicalReduction>
      <footfall:rotor link="FR_thigh">
        <!-- knee rotor on the thigh at the hip axis (cheetah3.md): the thigh frame origin -->
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
          <origin xyz="0.000476336896 -0.0139848482 0.0020856873" rpy="0 0 0"/>
          <mass value="0.53987"/>
          <inertia ixx="0.000595595912" ixy="-2.68423436e-05" ixz="0.000230076355" iyy="0.000866849021" iyz="-5.56159391e-05" izz="0.000306501901"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="FL_abad_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FL_abad_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FL_abad_motor">
      <!-- gear ratio 7.667 (cheetah3.md, abad); the rotor turns 7.667 x faster than the joint -->
      <mechanicalReduction>7.667</mechanicalReduction>
      <footfall:rotor link="trunk">
        <!-- ab/ad rotor in the body (cheetah3.md), placed on the ab/ad axis at the ab/ad joint (MIT's model builder puts it at (0, -bodyWidth/2, 0), flagged there as a bug; only the mass distribution depends on where along the axis it sits) -->
        <origin xyz="0.3 0.128 0" rpy="0 0 0"/>
        <axis xyz="1 0 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; left leg: MIT's values as given -->
          <origin xyz="0 0.00395367907 -0.000736294726" rpy="0 0 0"/>
          <mass value="0.49999"/>
          <inertia ixx="0.000982743308" ixy="0" ixz="0" iyy="0.00049531894" iyz="-1.42017441e-06" izz="0.000487804367"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="FL_hip_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FL_hip_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FL_hip_motor">
      <!-- gear ratio 7.667 (cheetah3.md, hip); the rotor turns 7.667 x faster than the joint -->
      <mechanicalReduction>7.667</mechanicalReduction>
      <footfall:rotor link="FL_abad">
        <!-- hip rotor on the ab/ad link at the hip axis (cheetah3.md), i.e. at the hip joint origin -->
        <origin xyz="0 0.045 0" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; left leg: MIT's values as given -->
          <origin xyz="0.00585476411 0.0125380204 0.00132444033" rpy="0 0 0"/>
          <mass value="0.5405"/>
          <inertia ixx="0.00034931423" ixy="0.000170376565" ixz="0.000219591191" iyy="0.000995894485" iyz="3.99464672e-05" izz="0.000809184943"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="FL_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FL_knee_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FL_knee_motor">
      <!-- gear ratio 8.846 (cheetah3.md, knee); the rotor turns 8.846 x faster than the joint -->
      <mechanicalReduction>8.846</mechanicalReduction>
      <footfall:rotor link="FL_thigh">
        <!-- knee rotor on the thigh at the hip axis (cheetah3.md): the thigh frame origin -->
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; left leg: MIT's values as given -->
          <origin xyz="0.000476336896 0.0139848482 0.0020856873" rpy="0 0 0"/>
          <mass value="0.53987"/>
          <inertia ixx="0.000595595912" ixy="2.68423436e-05" ixz="0.000230076355" iyy="0.000866849021" iyz="5.56159391e-05" izz="0.000306501901"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="RR_abad_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RR_abad_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="RR_abad_motor">
      <!-- gear ratio 7.667 (cheetah3.md, abad); the rotor turns 7.667 x faster than the joint -->
      <mechanicalReduction>7.667</mechanicalReduction>
      <footfall:rotor link="trunk">
        <!-- ab/ad rotor in the body (cheetah3.md), placed on the ab/ad axis at the ab/ad joint (MIT's model builder puts it at (0, -bodyWidth/2, 0), flagged there as a bug; only the mass distribution depends on where along the axis it sits) -->
        <origin xyz="-0.3 -0.128 0" rpy="0 0 0"/>
        <axis xyz="1 0 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
          <origin xyz="0 -0.00395367907 -0.000736294726" rpy="0 0 0"/>
          <mass value="0.49999"/>
          <inertia ixx="0.000982743308" ixy="-0" ixz="0" iyy="0.00049531894" iyz="1.42017441e-06" izz="0.000487804367"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="RR_hip_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RR_hip_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="RR_hip_motor">
      <!-- gear ratio 7.667 (cheetah3.md, hip); the rotor turns 7.667 x faster than the joint -->
      <mechanicalReduction>7.667</mechanicalReduction>
      <footfall:rotor link="RR_abad">
        <!-- hip rotor on the ab/ad link at the hip axis (cheetah3.md), i.e. at the hip joint origin -->
        <origin xyz="0 -0.045 0" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
          <origin xyz="0.00585476411 -0.0125380204 0.00132444033" rpy="0 0 0"/>
          <mass value="0.5405"/>
          <inertia ixx="0.00034931423" ixy="-0.000170376565" ixz="0.000219591191" iyy="0.000995894485" iyz="-3.99464672e-05" izz="0.000809184943"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="RR_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RR_knee_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="RR_knee_motor">
      <!-- gear ratio 8.846 (cheetah3.md, knee); the rotor turns 8.846 x faster than the joint -->
      <mechanicalReduction>8.846</mechanicalReduction>
      <footfall:rotor link="RR_thigh">
        <!-- knee rotor on the thigh at the hip axis (cheetah3.md): the thigh frame origin -->
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
          <origin xyz="0.000476336896 -0.0139848482 0.0020856873" rpy="0 0 0"/>
          <mass value="0.53987"/>
          <inertia ixx="0.000595595912" ixy="-2.68423436e-05" ixz="0.000230076355" iyy="0.000866849021" iyz="-5.56159391e-05" izz="0.000306501901"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="RL_abad_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RL_abad_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="RL_abad_motor">
      <!-- gear ratio 7.667 (cheetah3.md, abad); the rotor turns 7.667 x faster than the joint -->
      <mechanicalReduction>7.667</mechanicalReduction>
      <footfall:rotor link="trunk">
        <!-- ab/ad rotor in the body (cheetah3.md), placed on the ab/ad axis at the ab/ad joint (MIT's model builder puts it at (0, -bodyWidth/2, 0), flagged there as a bug; only the mass distribution depends on where along the axis it sits) -->
        <origin xyz="-0.3 0.128 0" rpy="0 0 0"/>
        <axis xyz="1 0 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; left leg: MIT's values as given -->
          <origin xyz="0 0.00395367907 -0.000736294726" rpy="0 0 0"/>
          <mass value="0.49999"/>
          <inertia ixx="0.000982743308" ixy="0" ixz="0" iyy="0.00049531894" iyz="-1.42017441e-06" izz="0.000487804367"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="RL_hip_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RL_hip_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="RL_hip_motor">
      <!-- gear ratio 7.667 (cheetah3.md, hip); the rotor turns 7.667 x faster than the joint -->
      <mechanicalReduction>7.667</mechanicalReduction>
      <footfall:rotor link="RL_abad">
        <!-- hip rotor on the ab/ad link at the hip axis (cheetah3.md), i.e. at the hip joint origin -->
        <origin xyz="0 0.045 0" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; left leg: MIT's values as given -->
          <origin xyz="0.00585476411 0.0125380204 0.00132444033" rpy="0 0 0"/>
          <mass value="0.5405"/>
          <inertia ixx="0.00034931423" ixy="0.000170376565" ixz="0.000219591191" iyy="0.000995894485" iyz="3.99464672e-05" izz="0.000809184943"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="RL_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RL_knee_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="RL_knee_motor">
      <!-- gear ratio 8.846 (cheetah3.md, knee); the rotor turns 8.846 x faster than the joint -->
      <mechanicalReduction>8.846</mechanicalReduction>
      <footfall:rotor link="RL_thigh">
        <!-- knee rotor on the thigh at the hip axis (cheetah3.md): the thigh frame origin -->
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <!-- MIT rotor (m, h, I about the rotor frame origin) converted like the links; left leg: MIT's values as given -->
          <origin xyz="0.000476336896 0.0139848482 0.0020856873" rpy="0 0 0"/>
          <mass value="0.53987"/>
          <inertia ixx="0.000595595912" ixy="2.68423436e-05" ixz="0.000230076355" iyy="0.000866849021" iyz="5.56159391e-05" izz="0.000306501901"/>
        </inertial>
      </footfall:rotor>
      <!-- K_t 0.266 N m/A, R 0.45 ohm, max motor torque 27.2 N m, battery 65 V (cheetah3.md) -->
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
</robot>
