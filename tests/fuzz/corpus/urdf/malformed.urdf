<?xml version="1.0"?>
<!-- footfall test fixture: broken XML. The <link name="bob"> element is never closed (and the
     <inertia> tag is cut off), so no XML parser can read this file; loading must fail with a
     message naming the file, not crash. -->
<robot name="malformed">
  <link name="world"/>
  <joint name="pivot" type="revolute">
    <parent link="world"/>
    <child link="bob"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="10"/>
  </joint>
  <link name="bob">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6"
</robot>
