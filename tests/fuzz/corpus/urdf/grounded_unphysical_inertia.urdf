<?xml version="1.0"?>
<!-- Regression: a fixed-base robot whose base link breaks the triangle inequality. The base is
     welded to the world, so its inertia is dropped with a warning; before, Simbody's Inertia
     constructor threw a SimTK::Exception (found by fuzzing). -->
<robot name="grounded_unphysical">
  <link name="world"/>
  <joint name="weld" type="fixed">
    <parent link="world"/>
    <child link="base"/>
  </joint>
  <link name="base">
    <inertial>
      <mass value="2"/>
      <inertia ixx="5.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="10"/>
  </joint>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
</robot>
