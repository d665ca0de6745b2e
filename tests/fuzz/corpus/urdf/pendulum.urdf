<?xml version="1.0"?>
<!-- footfall test fixture: a simple pendulum on a fixed base (root link "world", no inertial, is
     Ground). One revolute joint "pivot" at the world origin, axis +y; link "bob" carries 1.0 kg at
     (0, 0, -1.0) m, i.e. length L = 1.0 m, hanging straight down at q = 0.
     Point mass for the closed-form test: the bob's inertia about its COM is 1e-6 kg m^2 (isotropic,
     only so that the body is not singular), so the pendulum's inertia about the pivot is
     m L^2 + 1e-6 = 1.000001 kg m^2 and its small-angle period 2 pi sqrt((m L^2 + 1e-6) / (m g L)) is
     2 pi sqrt(L / g) to a relative 5e-7. No <dynamics>: no damping, no friction.
     The position limit (+-pi) is there because URDF requires one on a revolute joint. -->
<robot name="pendulum">
  <link name="world"/>
  <joint name="pivot" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="bob"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="1000" velocity="1000"/>
  </joint>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 -1.0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
</robot>
