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
  - trunk: uniform box 0.600 x 0.256 x 0.200 m, 26.6 kg. The four ab/ad rotors (about 0.5 kg
    each, in the body) are NOT added: the 26.6 kg body is taken to include them, which keeps the
    total at the papers' "about 45 kg" (adding them would give 47.1 kg).
  - Leg links from MIT's (m, h = m c, inertia about the link frame origin, MIT link frame):
        c = h / m,   I_com = I_origin - m (|c|^2 I3 - c c^T)
    then, for the thigh and shank, the pi-about-z turn undone (x, y of c negated; Ixz, Iyz
    negated). Right legs mirror y (c_y, Ixy, Iyz negated). URDF <inertial>: COM in the link
    frame, inertia about the COM in axes parallel to the link frame.
  - Rotors lumped as 0.5 kg point masses (cheetah3.md: 0.50-0.54 kg each): the hip rotor into
    L_abad at the hip axis (0, +-0.045, 0), the knee rotor into L_thigh at the hip axis (its
    origin); combined with the parallel-axis theorem before converting to the COM. Each rotor's
    own inertia and the reflected rotor inertia (rotor inertia x gear ratio^2) are deliberately
    NOT modelled (a documented plant/estimator mismatch).
  - Every I_com was checked positive definite with principal moments satisfying the triangle
    inequality. MIT's bare link inertias are nearly planar (triangle margins about 1e-7 kg m^2);
    the shank keeps that thin margin (7.5e-8 kg m^2), so its numbers carry 9 digits.
  - Totals: trunk 26.6 kg; per leg 2.1453 (abad) + 1.5712 (thigh) + 0.90194 (shank)
    = 4.61844 kg; robot 26.6 + 4 x 4.61844 = 45.07376 kg (papers: about 45 kg).
  - L_foot has no <inertial>: it is a massless marker merged into the shank.

  Joints
  - effort = max motor torque 27.2 N m x gear ratio (cheetah3.md): ab/ad and hip
    27.2 x 7.667 = 208.542 N m, knee 27.2 x 8.846 = 240.611 N m.
  - velocity = no-load speed bound, battery voltage / torque constant (in SI the back-EMF
    constant equals Kt): 65 V / 0.266 N m/A = 244.4 rad/s at the motor, divided by the gear
    ratio: 31.9 rad/s (ab/ad, hip), 27.6 rad/s (knee). An upper bound, not a measured figure.
  - position limits: not in cheetah3.md; assumed plausible values for Cheetah 3's range:
    ab/ad [-1.0, 1.0] rad, hip [-2.6, 2.6] rad, knee [-0.1, 2.6] rad (0 = straight leg lies
    inside the range with 0.1 rad to spare, so a straight-knee pose does not sit on the stop).
  - <dynamics damping="0.1" friction="1.0"/>: MIT's simulator joint damping 0.1 N m s/rad and
    dry friction 1 N m (cheetah3.md).
-->
<robot name="cheetah3">

  <link name="trunk">
    <!-- uniform box 0.600 x 0.256 x 0.200 m, 26.6 kg (cheetah3.md, Geometry); COM at the box
         centre = trunk origin; inertia of the box, m/12 (b^2 + c^2) etc. -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="26.6"/>
      <inertia ixx="0.233938133" ixy="0" ixz="0" iyy="0.886666667" iyz="0" izz="0.943271467"/>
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
      <!-- ab/ad link 1.6453 kg + hip rotor 0.5 kg (point mass at the hip axis, (0, -0.045, 0)); right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="0 -0.0594648767 -0.00337859507" rpy="0 0 0"/>
      <mass value="2.1453"/>
      <inertia ixx="0.000273877284" ixy="0" ixz="0" iyy="0.000247011605" iyz="-2.35126271e-05" izz="0.000247365678"/>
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
      <!-- thigh (hip link) 1.0712 kg + knee rotor 0.5 kg (point mass on the hip axis = this frame's origin); MIT frame's pi-about-z turn undone; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="0.000481415479 -0.0202424898 -0.0666687882" rpy="0 0 0"/>
      <mass value="1.5712"/>
      <inertia ixx="0.012582632" ixy="0.000396338581" ixz="-0.00126772827" iyy="0.0115850803" iyz="0.00224987081" izz="0.00247122347"/>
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
      <!-- ab/ad link 1.6453 kg + hip rotor 0.5 kg (point mass at the hip axis, (0, +0.045, 0)); left leg: MIT's values as given -->
      <origin xyz="0 0.0594648767 -0.00337859507" rpy="0 0 0"/>
      <mass value="2.1453"/>
      <inertia ixx="0.000273877284" ixy="0" ixz="0" iyy="0.000247011605" iyz="2.35126271e-05" izz="0.000247365678"/>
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
      <!-- thigh (hip link) 1.0712 kg + knee rotor 0.5 kg (point mass on the hip axis = this frame's origin); MIT frame's pi-about-z turn undone; left leg: MIT's values as given -->
      <origin xyz="0.000481415479 0.0202424898 -0.0666687882" rpy="0 0 0"/>
      <mass value="1.5712"/>
      <inertia ixx="0.012582632" ixy="-0.000396338581" ixz="-0.00126772827" iyy="0.0115850803" iyz="-0.00224987081" izz="0.00247122347"/>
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
      <!-- ab/ad link 1.6453 kg + hip rotor 0.5 kg (point mass at the hip axis, (0, -0.045, 0)); right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="0 -0.0594648767 -0.00337859507" rpy="0 0 0"/>
      <mass value="2.1453"/>
      <inertia ixx="0.000273877284" ixy="0" ixz="0" iyy="0.000247011605" iyz="-2.35126271e-05" izz="0.000247365678"/>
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
      <!-- thigh (hip link) 1.0712 kg + knee rotor 0.5 kg (point mass on the hip axis = this frame's origin); MIT frame's pi-about-z turn undone; right leg: left-leg values mirrored in y (c_y, ixy, iyz negated) -->
      <origin xyz="0.000481415479 -0.0202424898 -0.0666687882" rpy="0 0 0"/>
      <mass value="1.5712"/>
      <inertia ixx="0.012582632" ixy="0.000396338581" ixz="-0.00126772827" iyy="0.0115850803" iyz="0.00224987081" izz="0.00247122347"/>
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
      <!-- ab/ad link 1.6453 kg + hip rotor 0.5 kg (point mass at the hip axis, (0, +0.045, 0)); left leg: MIT's values as given -->
      <origin xyz="0 0.0594648767 -0.00337859507" rpy="0 0 0"/>
      <mass value="2.1453"/>
      <inertia ixx="0.000273877284" ixy="0" ixz="0" iyy="0.000247011605" iyz="2.35126271e-05" izz="0.000247365678"/>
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
      <!-- thigh (hip link) 1.0712 kg + knee rotor 0.5 kg (point mass on the hip axis = this frame's origin); MIT frame's pi-about-z turn undone; left leg: MIT's values as given -->
      <origin xyz="0.000481415479 0.0202424898 -0.0666687882" rpy="0 0 0"/>
      <mass value="1.5712"/>
      <inertia ixx="0.012582632" ixy="-0.000396338581" ixz="-0.00126772827" iyy="0.0115850803" iyz="-0.00224987081" izz="0.00247122347"/>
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
</robot>
