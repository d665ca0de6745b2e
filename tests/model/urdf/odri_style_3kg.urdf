<?xml version="1.0"?>
<!-- footfall test robot (tests/model/urdf/make_test_urdfs.py).
Convention: ODRI / Solo (legs FL/FR/HL/HR, joints *_HAA / *_HFE / *_KFE, feet *_FOOT).
Patterns: point masses (zero inertia) on the feet and for the electronics, fixed to physical
links; knee limits that allow both directions (the MIT sign, positive, is taken). 3.0 kg. -->
<robot name="odri_style_3kg">
  <link name="base_link"><inertial><origin xyz="0 0 0"/><mass value="1.5"/><inertia ixx="0.0015625" ixy="0" ixz="0" iyy="0.0203125" iyz="0" izz="0.02125"/></inertial></link>
  <joint name="electronics_joint" type="fixed"><origin xyz="0 0 0.02"/><parent link="base_link"/><child link="electronics"/></joint>
  <link name="electronics"><inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="FL_HAA" type="revolute"><origin xyz="0.19 0.09 0"/><parent link="base_link"/><child link="FL_SHOULDER"/><axis xyz="1 0 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FL_SHOULDER"><inertial><origin xyz="0 0.007 0"/><mass value="0.1"/><inertia ixx="2.48037e-05" ixy="0" ixz="0" iyy="3.03407e-05" iyz="0" izz="2.48037e-05"/></inertial></link>
  <joint name="FL_HFE" type="revolute"><origin xyz="0 0.014 0"/><parent link="FL_SHOULDER"/><child link="FL_UPPER_LEG"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FL_UPPER_LEG"><inertial><origin xyz="0 0 -0.08"/><mass value="0.15"/><inertia ixx="0.000325689" ixy="0" ixz="0" iyy="0.000325689" iyz="0" izz="1.13778e-05"/></inertial></link>
  <joint name="FL_KFE" type="revolute"><origin xyz="0 0 -0.16"/><parent link="FL_UPPER_LEG"/><child link="FL_LOWER_LEG"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FL_LOWER_LEG"><inertial><origin xyz="0 0 -0.08"/><mass value="0.03"/><inertia ixx="6.44444e-05" ixy="0" ixz="0" iyy="6.44444e-05" iyz="0" izz="8.88889e-07"/></inertial></link>
  <joint name="FL_FOOT_fixed" type="fixed"><origin xyz="0 0 -0.16"/><parent link="FL_LOWER_LEG"/><child link="FL_FOOT"/></joint>
  <link name="FL_FOOT"><inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.016"/></geometry></collision></link>
  <joint name="FR_HAA" type="revolute"><origin xyz="0.19 -0.09 0"/><parent link="base_link"/><child link="FR_SHOULDER"/><axis xyz="1 0 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FR_SHOULDER"><inertial><origin xyz="0 -0.007 0"/><mass value="0.1"/><inertia ixx="2.48037e-05" ixy="0" ixz="0" iyy="3.03407e-05" iyz="0" izz="2.48037e-05"/></inertial></link>
  <joint name="FR_HFE" type="revolute"><origin xyz="0 -0.014 0"/><parent link="FR_SHOULDER"/><child link="FR_UPPER_LEG"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FR_UPPER_LEG"><inertial><origin xyz="0 0 -0.08"/><mass value="0.15"/><inertia ixx="0.000325689" ixy="0" ixz="0" iyy="0.000325689" iyz="0" izz="1.13778e-05"/></inertial></link>
  <joint name="FR_KFE" type="revolute"><origin xyz="0 0 -0.16"/><parent link="FR_UPPER_LEG"/><child link="FR_LOWER_LEG"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FR_LOWER_LEG"><inertial><origin xyz="0 0 -0.08"/><mass value="0.03"/><inertia ixx="6.44444e-05" ixy="0" ixz="0" iyy="6.44444e-05" iyz="0" izz="8.88889e-07"/></inertial></link>
  <joint name="FR_FOOT_fixed" type="fixed"><origin xyz="0 0 -0.16"/><parent link="FR_LOWER_LEG"/><child link="FR_FOOT"/></joint>
  <link name="FR_FOOT"><inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.016"/></geometry></collision></link>
  <joint name="HL_HAA" type="revolute"><origin xyz="-0.19 0.09 0"/><parent link="base_link"/><child link="HL_SHOULDER"/><axis xyz="1 0 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="HL_SHOULDER"><inertial><origin xyz="0 0.007 0"/><mass value="0.1"/><inertia ixx="2.48037e-05" ixy="0" ixz="0" iyy="3.03407e-05" iyz="0" izz="2.48037e-05"/></inertial></link>
  <joint name="HL_HFE" type="revolute"><origin xyz="0 0.014 0"/><parent link="HL_SHOULDER"/><child link="HL_UPPER_LEG"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="HL_UPPER_LEG"><inertial><origin xyz="0 0 -0.08"/><mass value="0.15"/><inertia ixx="0.000325689" ixy="0" ixz="0" iyy="0.000325689" iyz="0" izz="1.13778e-05"/></inertial></link>
  <joint name="HL_KFE" type="revolute"><origin xyz="0 0 -0.16"/><parent link="HL_UPPER_LEG"/><child link="HL_LOWER_LEG"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="HL_LOWER_LEG"><inertial><origin xyz="0 0 -0.08"/><mass value="0.03"/><inertia ixx="6.44444e-05" ixy="0" ixz="0" iyy="6.44444e-05" iyz="0" izz="8.88889e-07"/></inertial></link>
  <joint name="HL_FOOT_fixed" type="fixed"><origin xyz="0 0 -0.16"/><parent link="HL_LOWER_LEG"/><child link="HL_FOOT"/></joint>
  <link name="HL_FOOT"><inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.016"/></geometry></collision></link>
  <joint name="HR_HAA" type="revolute"><origin xyz="-0.19 -0.09 0"/><parent link="base_link"/><child link="HR_SHOULDER"/><axis xyz="1 0 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="HR_SHOULDER"><inertial><origin xyz="0 -0.007 0"/><mass value="0.1"/><inertia ixx="2.48037e-05" ixy="0" ixz="0" iyy="3.03407e-05" iyz="0" izz="2.48037e-05"/></inertial></link>
  <joint name="HR_HFE" type="revolute"><origin xyz="0 -0.014 0"/><parent link="HR_SHOULDER"/><child link="HR_UPPER_LEG"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="HR_UPPER_LEG"><inertial><origin xyz="0 0 -0.08"/><mass value="0.15"/><inertia ixx="0.000325689" ixy="0" ixz="0" iyy="0.000325689" iyz="0" izz="1.13778e-05"/></inertial></link>
  <joint name="HR_KFE" type="revolute"><origin xyz="0 0 -0.16"/><parent link="HR_UPPER_LEG"/><child link="HR_LOWER_LEG"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="2.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="HR_LOWER_LEG"><inertial><origin xyz="0 0 -0.08"/><mass value="0.03"/><inertia ixx="6.44444e-05" ixy="0" ixz="0" iyy="6.44444e-05" iyz="0" izz="8.88889e-07"/></inertial></link>
  <joint name="HR_FOOT_fixed" type="fixed"><origin xyz="0 0 -0.16"/><parent link="HR_LOWER_LEG"/><child link="HR_FOOT"/></joint>
  <link name="HR_FOOT"><inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.016"/></geometry></collision></link>
</robot>
