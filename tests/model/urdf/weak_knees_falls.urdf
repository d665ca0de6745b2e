<?xml version="1.0"?>
<!-- footfall test robot (tests/model/urdf/make_test_urdfs.py).
Convention: Unitree (as unitree_style_12kg.urdf, without the dummy root and the imu frame).
Pattern: a robot that falls: knee effort limits of 0.5 N m where standing needs about 10 N m.
`footfall stand` and `footfall run` must exit non-zero on it. 12.7 kg. -->
<robot name="weak_knees_falls">
  <link name="trunk"><inertial><origin xyz="0.01 0 0"/><mass value="5.2"/><inertia ixx="0.00875333" ixy="0" ixz="0" iyy="0.0678167" iyz="0" izz="0.0660833"/></inertial></link>
  <joint name="FR_hip_joint" type="revolute"><origin xyz="0.19 -0.047 0"/><parent link="trunk"/><child link="FR_hip"/><axis xyz="1 0 0"/><limit lower="-0.86" upper="0.86" effort="23.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FR_hip"><inertial><origin xyz="0 -0.04 0"/><mass value="0.68"/><inertia ixx="0.000749487" ixy="0" ixz="0" iyy="0.000365641" iyz="0" izz="0.000749487"/></inertial></link>
  <joint name="FR_thigh_joint" type="revolute"><origin xyz="0 -0.08 0"/><parent link="FR_hip"/><child link="FR_thigh"/><axis xyz="0 1 0"/><limit lower="-0.69" upper="4.5" effort="23.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FR_thigh"><inertial><origin xyz="0 0 -0.1065"/><mass value="1"/><inertia ixx="0.00384796" ixy="0" ixz="0" iyy="0.00384796" iyz="0" izz="0.000134427"/></inertial></link>
  <joint name="FR_calf_joint" type="revolute"><origin xyz="0 0 -0.213"/><parent link="FR_thigh"/><child link="FR_calf"/><axis xyz="0 1 0"/><limit lower="-2.7" upper="-0.9" effort="0.5" velocity="20"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FR_calf"><inertial><origin xyz="0 0 -0.1065"/><mass value="0.2"/><inertia ixx="0.000761401" ixy="0" ixz="0" iyy="0.000761401" iyz="0" izz="1.05021e-05"/></inertial></link>
  <joint name="FR_foot_fixed" type="fixed"><origin xyz="0 0 -0.213"/><parent link="FR_calf"/><child link="FR_foot"/></joint>
  <link name="FR_foot"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="FL_hip_joint" type="revolute"><origin xyz="0.19 0.047 0"/><parent link="trunk"/><child link="FL_hip"/><axis xyz="1 0 0"/><limit lower="-0.86" upper="0.86" effort="23.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FL_hip"><inertial><origin xyz="0 0.04 0"/><mass value="0.68"/><inertia ixx="0.000749487" ixy="0" ixz="0" iyy="0.000365641" iyz="0" izz="0.000749487"/></inertial></link>
  <joint name="FL_thigh_joint" type="revolute"><origin xyz="0 0.08 0"/><parent link="FL_hip"/><child link="FL_thigh"/><axis xyz="0 1 0"/><limit lower="-0.69" upper="4.5" effort="23.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FL_thigh"><inertial><origin xyz="0 0 -0.1065"/><mass value="1"/><inertia ixx="0.00384796" ixy="0" ixz="0" iyy="0.00384796" iyz="0" izz="0.000134427"/></inertial></link>
  <joint name="FL_calf_joint" type="revolute"><origin xyz="0 0 -0.213"/><parent link="FL_thigh"/><child link="FL_calf"/><axis xyz="0 1 0"/><limit lower="-2.7" upper="-0.9" effort="0.5" velocity="20"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="FL_calf"><inertial><origin xyz="0 0 -0.1065"/><mass value="0.2"/><inertia ixx="0.000761401" ixy="0" ixz="0" iyy="0.000761401" iyz="0" izz="1.05021e-05"/></inertial></link>
  <joint name="FL_foot_fixed" type="fixed"><origin xyz="0 0 -0.213"/><parent link="FL_calf"/><child link="FL_foot"/></joint>
  <link name="FL_foot"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="RR_hip_joint" type="revolute"><origin xyz="-0.19 -0.047 0"/><parent link="trunk"/><child link="RR_hip"/><axis xyz="1 0 0"/><limit lower="-0.86" upper="0.86" effort="23.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RR_hip"><inertial><origin xyz="0 -0.04 0"/><mass value="0.68"/><inertia ixx="0.000749487" ixy="0" ixz="0" iyy="0.000365641" iyz="0" izz="0.000749487"/></inertial></link>
  <joint name="RR_thigh_joint" type="revolute"><origin xyz="0 -0.08 0"/><parent link="RR_hip"/><child link="RR_thigh"/><axis xyz="0 1 0"/><limit lower="-0.69" upper="4.5" effort="23.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RR_thigh"><inertial><origin xyz="0 0 -0.1065"/><mass value="1"/><inertia ixx="0.00384796" ixy="0" ixz="0" iyy="0.00384796" iyz="0" izz="0.000134427"/></inertial></link>
  <joint name="RR_calf_joint" type="revolute"><origin xyz="0 0 -0.213"/><parent link="RR_thigh"/><child link="RR_calf"/><axis xyz="0 1 0"/><limit lower="-2.7" upper="-0.9" effort="0.5" velocity="20"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RR_calf"><inertial><origin xyz="0 0 -0.1065"/><mass value="0.2"/><inertia ixx="0.000761401" ixy="0" ixz="0" iyy="0.000761401" iyz="0" izz="1.05021e-05"/></inertial></link>
  <joint name="RR_foot_fixed" type="fixed"><origin xyz="0 0 -0.213"/><parent link="RR_calf"/><child link="RR_foot"/></joint>
  <link name="RR_foot"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="RL_hip_joint" type="revolute"><origin xyz="-0.19 0.047 0"/><parent link="trunk"/><child link="RL_hip"/><axis xyz="1 0 0"/><limit lower="-0.86" upper="0.86" effort="23.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RL_hip"><inertial><origin xyz="0 0.04 0"/><mass value="0.68"/><inertia ixx="0.000749487" ixy="0" ixz="0" iyy="0.000365641" iyz="0" izz="0.000749487"/></inertial></link>
  <joint name="RL_thigh_joint" type="revolute"><origin xyz="0 0.08 0"/><parent link="RL_hip"/><child link="RL_thigh"/><axis xyz="0 1 0"/><limit lower="-0.69" upper="4.5" effort="23.7" velocity="30"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RL_thigh"><inertial><origin xyz="0 0 -0.1065"/><mass value="1"/><inertia ixx="0.00384796" ixy="0" ixz="0" iyy="0.00384796" iyz="0" izz="0.000134427"/></inertial></link>
  <joint name="RL_calf_joint" type="revolute"><origin xyz="0 0 -0.213"/><parent link="RL_thigh"/><child link="RL_calf"/><axis xyz="0 1 0"/><limit lower="-2.7" upper="-0.9" effort="0.5" velocity="20"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RL_calf"><inertial><origin xyz="0 0 -0.1065"/><mass value="0.2"/><inertia ixx="0.000761401" ixy="0" ixz="0" iyy="0.000761401" iyz="0" izz="1.05021e-05"/></inertial></link>
  <joint name="RL_foot_fixed" type="fixed"><origin xyz="0 0 -0.213"/><parent link="RL_calf"/><child link="RL_foot"/></joint>
  <link name="RL_foot"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision></link>
</robot>
