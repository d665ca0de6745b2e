<?xml version="1.0"?>
<!-- footfall test fixture: the pendulum of pendulum.urdf (1.0 kg point mass at L = 1.0 m on a
     fixed base, axis +y, inertia about the pivot m L^2 + 1e-6 = 1.000001 kg m^2) with a narrow
     position limit [-0.5, 0.3] rad for the joint limit force (joint_limit_test.cpp), and a second
     link on a continuous joint (no limit) carrying 0.1 kg at 0.2 m, damped (0.04 N m s/rad, used
     only with ModelOptions::joint_friction: a 0.1 s time constant, so a static test settles). -->
<robot name="limited_pendulum">
  <link name="world"/>
  <joint name="pivot" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="bob"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.3" effort="1000" velocity="1000"/>
  </joint>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 -1.0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
  <joint name="wheel" type="continuous">
    <origin xyz="0 0 -1.0" rpy="0 0 0"/>
    <parent link="bob"/>
    <child link="disc"/>
    <axis xyz="0 1 0"/>
    <limit effort="1000" velocity="1000"/>
    <dynamics damping="0.04"/>
  </joint>
  <link name="disc">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
</robot>
