<?xml version="1.0"?>
<!-- footfall test robot (tests/model/urdf/make_test_urdfs.py).
Convention: ANYbotics / IIT (legs LF/RF/LH/RH, joints *_HAA / *_HFE / *_KFE, feet *_FOOT).
Patterns: a root link "base" without <inertial> whose mass sits on a fixed "base_inertia" link;
a sensor link "lidar" whose inertia breaks the triangle inequality (izz > ixx + iyy); a battery
point mass with zero inertia; front knees bend negative, hind knees positive (X stance), as
their limits allow. 80 kg. -->
<robot name="anybotics_style_80kg">
  <link name="base"></link>
  <joint name="base_to_base_inertia" type="fixed"><origin xyz="0 0 0"/><parent link="base"/><child link="base_inertia"/></joint>
  <link name="base_inertia"><inertial><origin xyz="0 0 0"/><mass value="50"/><inertia ixx="0.541667" ixy="0" ixz="0" iyy="2.83333" iyz="0" izz="3.04167"/></inertial></link>
  <joint name="base_to_lidar" type="fixed"><origin xyz="0.3 0 0.12"/><parent link="base"/><child link="lidar"/></joint>
  <link name="lidar"><inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.01"/></inertial></link>
  <joint name="base_to_battery" type="fixed"><origin xyz="0 0 -0.05"/><parent link="base"/><child link="battery"/></joint>
  <link name="battery"><inertial><origin xyz="0 0 0"/><mass value="6"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="LF_HAA" type="revolute"><origin xyz="0.35 0.12 0"/><parent link="base"/><child link="LF_HIP"/><axis xyz="1 0 0"/><limit lower="-0.7" upper="0.7" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LF_HIP"><inertial><origin xyz="0 0.05 0"/><mass value="2"/><inertia ixx="0.00346667" ixy="0" ixz="0" iyy="0.00213333" iyz="0" izz="0.00346667"/></inertial></link>
  <joint name="LF_HFE" type="revolute"><origin xyz="0 0.1 0"/><parent link="LF_HIP"/><child link="LF_THIGH"/><axis xyz="0 1 0"/><limit lower="-9.42" upper="9.42" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LF_THIGH"><inertial><origin xyz="0 0 -0.15"/><mass value="3"/><inertia ixx="0.0229" ixy="0" ixz="0" iyy="0.0229" iyz="0" izz="0.0008"/></inertial></link>
  <joint name="LF_KFE" type="revolute"><origin xyz="0 0 -0.3"/><parent link="LF_THIGH"/><child link="LF_SHANK"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="0.1" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LF_SHANK"><inertial><origin xyz="0 0 -0.16"/><mass value="1"/><inertia ixx="0.00858542" ixy="0" ixz="0" iyy="0.00858542" iyz="0" izz="0.000104167"/></inertial></link>
  <joint name="LF_FOOT_fixed" type="fixed"><origin xyz="0 0 -0.32"/><parent link="LF_SHANK"/><child link="LF_FOOT"/></joint>
  <link name="LF_FOOT"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="RF_HAA" type="revolute"><origin xyz="0.35 -0.12 0"/><parent link="base"/><child link="RF_HIP"/><axis xyz="1 0 0"/><limit lower="-0.7" upper="0.7" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RF_HIP"><inertial><origin xyz="0 -0.05 0"/><mass value="2"/><inertia ixx="0.00346667" ixy="0" ixz="0" iyy="0.00213333" iyz="0" izz="0.00346667"/></inertial></link>
  <joint name="RF_HFE" type="revolute"><origin xyz="0 -0.1 0"/><parent link="RF_HIP"/><child link="RF_THIGH"/><axis xyz="0 1 0"/><limit lower="-9.42" upper="9.42" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RF_THIGH"><inertial><origin xyz="0 0 -0.15"/><mass value="3"/><inertia ixx="0.0229" ixy="0" ixz="0" iyy="0.0229" iyz="0" izz="0.0008"/></inertial></link>
  <joint name="RF_KFE" type="revolute"><origin xyz="0 0 -0.3"/><parent link="RF_THIGH"/><child link="RF_SHANK"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="0.1" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RF_SHANK"><inertial><origin xyz="0 0 -0.16"/><mass value="1"/><inertia ixx="0.00858542" ixy="0" ixz="0" iyy="0.00858542" iyz="0" izz="0.000104167"/></inertial></link>
  <joint name="RF_FOOT_fixed" type="fixed"><origin xyz="0 0 -0.32"/><parent link="RF_SHANK"/><child link="RF_FOOT"/></joint>
  <link name="RF_FOOT"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="LH_HAA" type="revolute"><origin xyz="-0.35 0.12 0"/><parent link="base"/><child link="LH_HIP"/><axis xyz="1 0 0"/><limit lower="-0.7" upper="0.7" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LH_HIP"><inertial><origin xyz="0 0.05 0"/><mass value="2"/><inertia ixx="0.00346667" ixy="0" ixz="0" iyy="0.00213333" iyz="0" izz="0.00346667"/></inertial></link>
  <joint name="LH_HFE" type="revolute"><origin xyz="0 0.1 0"/><parent link="LH_HIP"/><child link="LH_THIGH"/><axis xyz="0 1 0"/><limit lower="-9.42" upper="9.42" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LH_THIGH"><inertial><origin xyz="0 0 -0.15"/><mass value="3"/><inertia ixx="0.0229" ixy="0" ixz="0" iyy="0.0229" iyz="0" izz="0.0008"/></inertial></link>
  <joint name="LH_KFE" type="revolute"><origin xyz="0 0 -0.3"/><parent link="LH_THIGH"/><child link="LH_SHANK"/><axis xyz="0 1 0"/><limit lower="-0.1" upper="2.6" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LH_SHANK"><inertial><origin xyz="0 0 -0.16"/><mass value="1"/><inertia ixx="0.00858542" ixy="0" ixz="0" iyy="0.00858542" iyz="0" izz="0.000104167"/></inertial></link>
  <joint name="LH_FOOT_fixed" type="fixed"><origin xyz="0 0 -0.32"/><parent link="LH_SHANK"/><child link="LH_FOOT"/></joint>
  <link name="LH_FOOT"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="RH_HAA" type="revolute"><origin xyz="-0.35 -0.12 0"/><parent link="base"/><child link="RH_HIP"/><axis xyz="1 0 0"/><limit lower="-0.7" upper="0.7" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RH_HIP"><inertial><origin xyz="0 -0.05 0"/><mass value="2"/><inertia ixx="0.00346667" ixy="0" ixz="0" iyy="0.00213333" iyz="0" izz="0.00346667"/></inertial></link>
  <joint name="RH_HFE" type="revolute"><origin xyz="0 -0.1 0"/><parent link="RH_HIP"/><child link="RH_THIGH"/><axis xyz="0 1 0"/><limit lower="-9.42" upper="9.42" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RH_THIGH"><inertial><origin xyz="0 0 -0.15"/><mass value="3"/><inertia ixx="0.0229" ixy="0" ixz="0" iyy="0.0229" iyz="0" izz="0.0008"/></inertial></link>
  <joint name="RH_KFE" type="revolute"><origin xyz="0 0 -0.3"/><parent link="RH_THIGH"/><child link="RH_SHANK"/><axis xyz="0 1 0"/><limit lower="-0.1" upper="2.6" effort="200" velocity="15"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RH_SHANK"><inertial><origin xyz="0 0 -0.16"/><mass value="1"/><inertia ixx="0.00858542" ixy="0" ixz="0" iyy="0.00858542" iyz="0" izz="0.000104167"/></inertial></link>
  <joint name="RH_FOOT_fixed" type="fixed"><origin xyz="0 0 -0.32"/><parent link="RH_SHANK"/><child link="RH_FOOT"/></joint>
  <link name="RH_FOOT"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision></link>
</robot>
