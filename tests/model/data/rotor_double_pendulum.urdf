<?xml version="1.0"?>
<!-- footfall test fixture: a planar double pendulum with geared rotors (the URDF transmission
     extension, model/include/footfall/model/robot_description.hpp).
     Ground "world" -fixed-> "base" (welded, 1 kg) -j1 (axis +y at the origin)-> "link1"
     -j2 (axis +y at (0, 0, -0.5))-> "link2". Every axis is +y, so the motion is planar.
     Rotors, each axisymmetric about +y with its COM on its axis (so the closed form is short):
       j1: gear ratio 6, rotor on base at the origin, 0.4 kg, spin inertia I1 = 4e-4 kg m^2;
       j2: gear ratio 9, rotor on link1 at (0, 0, -0.1) (d = 0.1 m from the j1 axis), 0.3 kg,
           spin inertia I2 = 3e-4 kg m^2.
     With all axes parallel, rotor 2 turns at qd1 + 9 qd2 and its COM moves with link1, so the
     rotors add to the mass matrix exactly
       dM = [[36 I1 + I2 + 0.3 d^2, 9 I2], [9 I2, 81 I2]]
     and to the generalized gravity 0.3 g d sin(q1) on j1 (rotor 1 does not move).
     j1 also has a motor (MIT's constants); no <dynamics>: no friction. -->
<robot name="rotor_double_pendulum" xmlns:footfall="https://footfall.invalid/urdf">
  <link name="world"/>
  <joint name="weld" type="fixed">
    <parent link="world"/>
    <child link="base"/>
  </joint>
  <link name="base">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j1" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="link1"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.012"/>
    </inertial>
  </link>
  <joint name="j2" type="continuous">
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <transmission name="j1_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="j1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="j1_motor">
      <mechanicalReduction>6</mechanicalReduction>
      <footfall:rotor link="base">
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <mass value="0.4"/>
          <inertia ixx="2.1e-4" ixy="0" ixz="0" iyy="4e-4" iyz="0" izz="2.1e-4"/>
        </inertial>
      </footfall:rotor>
      <footfall:motor torque_constant="0.266" resistance="0.45" max_torque="27.2" max_voltage="65"/>
    </actuator>
  </transmission>
  <transmission name="j2_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="j2"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="j2_motor">
      <mechanicalReduction>9</mechanicalReduction>
      <footfall:rotor link="link1">
        <origin xyz="0 0 -0.1" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <inertial>
          <mass value="0.3"/>
          <inertia ixx="1.6e-4" ixy="0" ixz="0" iyy="3e-4" iyz="0" izz="1.6e-4"/>
        </inertial>
      </footfall:rotor>
    </actuator>
  </transmission>
</robot>
