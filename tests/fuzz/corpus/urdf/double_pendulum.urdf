<?xml version="1.0"?>
<!-- footfall test fixture: a planar double pendulum on a fixed base (root link "world", no
     inertial, is Ground). Joint "pivot1" at the world origin, axis +y, to link "bob1"; joint
     "pivot2" at (0, 0, -1.0) m in bob1 (at bob1's mass), axis +y, to link "bob2". Each bob is a
     1.0 kg point mass 1.0 m below its own joint (inertia about its COM 1e-6 kg m^2, isotropic, only so
     that the body is not singular). At q = 0 both hang straight down. No <dynamics>: no damping,
     no friction. The +-pi position limits are there because URDF requires them on revolute joints. -->
<robot name="double_pendulum">
  <link name="world"/>
  <joint name="pivot1" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="bob1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="1000" velocity="1000"/>
  </joint>
  <link name="bob1">
    <inertial>
      <origin xyz="0 0 -1.0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
  <joint name="pivot2" type="revolute">
    <origin xyz="0 0 -1.0" rpy="0 0 0"/>
    <parent link="bob1"/>
    <child link="bob2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="1000" velocity="1000"/>
  </joint>
  <link name="bob2">
    <inertial>
      <origin xyz="0 0 -1.0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
</robot>
