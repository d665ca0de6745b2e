<?xml version="1.0"?>
<!-- footfall test fixture: model/urdf/cheetah3.urdf (comments removed) with RL_knee_joint made
     fixed: 12 bodies. A leg map naming RL_knee_joint as RL's knee must be a ModelError ("leg RL:
     joint 'RL_knee_joint' is not a revolute joint of the robot"); the
     loader used to read one past the last body here. -->
<robot name="fixed_rl_knee">
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="26.6"/>
      <inertia ixx="0.233938133" ixy="0" ixz="0" iyy="0.886666667" iyz="0" izz="0.943271467"/>
    </inertial>
    <visual>
      <geometry><box size="0.600 0.256 0.200"/></geometry>
    </visual>
  </link>
  <joint name="FR_abad_joint" type="revolute">
    <origin xyz="0.3 -0.128 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="FR_abad"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FR_abad">
    <inertial>
      <origin xyz="0 -0.0594648767 -0.00337859507" rpy="0 0 0"/>
      <mass value="2.1453"/>
      <inertia ixx="0.000273877284" ixy="0" ixz="0" iyy="0.000247011605" iyz="-2.35126271e-05" izz="0.000247365678"/>
    </inertial>
  </link>
  <joint name="FR_hip_joint" type="revolute">
    <origin xyz="0 -0.045 0" rpy="0 0 0"/>
    <parent link="FR_abad"/>
    <child link="FR_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="0.000481415479 -0.0202424898 -0.0666687882" rpy="0 0 0"/>
      <mass value="1.5712"/>
      <inertia ixx="0.012582632" ixy="0.000396338581" ixz="-0.00126772827" iyy="0.0115850803" iyz="0.00224987081" izz="0.00247122347"/>
    </inertial>
  </link>
  <joint name="FR_knee_joint" type="revolute">
    <origin xyz="0 0 -0.342" rpy="0 0 0"/>
    <parent link="FR_thigh"/>
    <child link="FR_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.6" effort="240.611" velocity="27.6"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FR_shank">
    <inertial>
      <origin xyz="-0.0245681531 0.00401722953 -0.0489156707" rpy="0 0 0"/>
      <mass value="0.90194"/>
      <inertia ixx="0.0205233339" ixy="-0.00136361779" ixz="0.00327862235" iyy="0.0244404838" iyz="-0.00050103615" izz="0.00500773867"/>
    </inertial>
  </link>
  <joint name="FR_foot_fixed" type="fixed">
    <origin xyz="0 0 -0.345" rpy="0 0 0"/>
    <parent link="FR_shank"/>
    <child link="FR_foot"/>
  </joint>
  <link name="FR_foot">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="FL_abad_joint" type="revolute">
    <origin xyz="0.3 0.128 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="FL_abad"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FL_abad">
    <inertial>
      <origin xyz="0 0.0594648767 -0.00337859507" rpy="0 0 0"/>
      <mass value="2.1453"/>
      <inertia ixx="0.000273877284" ixy="0" ixz="0" iyy="0.000247011605" iyz="2.35126271e-05" izz="0.000247365678"/>
    </inertial>
  </link>
  <joint name="FL_hip_joint" type="revolute">
    <origin xyz="0 0.045 0" rpy="0 0 0"/>
    <parent link="FL_abad"/>
    <child link="FL_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="0.000481415479 0.0202424898 -0.0666687882" rpy="0 0 0"/>
      <mass value="1.5712"/>
      <inertia ixx="0.012582632" ixy="-0.000396338581" ixz="-0.00126772827" iyy="0.0115850803" iyz="-0.00224987081" izz="0.00247122347"/>
    </inertial>
  </link>
  <joint name="FL_knee_joint" type="revolute">
    <origin xyz="0 0 -0.342" rpy="0 0 0"/>
    <parent link="FL_thigh"/>
    <child link="FL_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.6" effort="240.611" velocity="27.6"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="FL_shank">
    <inertial>
      <origin xyz="-0.0245681531 -0.00401722953 -0.0489156707" rpy="0 0 0"/>
      <mass value="0.90194"/>
      <inertia ixx="0.0205233339" ixy="0.00136361779" ixz="0.00327862235" iyy="0.0244404838" iyz="0.00050103615" izz="0.00500773867"/>
    </inertial>
  </link>
  <joint name="FL_foot_fixed" type="fixed">
    <origin xyz="0 0 -0.345" rpy="0 0 0"/>
    <parent link="FL_shank"/>
    <child link="FL_foot"/>
  </joint>
  <link name="FL_foot">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="RR_abad_joint" type="revolute">
    <origin xyz="-0.3 -0.128 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="RR_abad"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RR_abad">
    <inertial>
      <origin xyz="0 -0.0594648767 -0.00337859507" rpy="0 0 0"/>
      <mass value="2.1453"/>
      <inertia ixx="0.000273877284" ixy="0" ixz="0" iyy="0.000247011605" iyz="-2.35126271e-05" izz="0.000247365678"/>
    </inertial>
  </link>
  <joint name="RR_hip_joint" type="revolute">
    <origin xyz="0 -0.045 0" rpy="0 0 0"/>
    <parent link="RR_abad"/>
    <child link="RR_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RR_thigh">
    <inertial>
      <origin xyz="0.000481415479 -0.0202424898 -0.0666687882" rpy="0 0 0"/>
      <mass value="1.5712"/>
      <inertia ixx="0.012582632" ixy="0.000396338581" ixz="-0.00126772827" iyy="0.0115850803" iyz="0.00224987081" izz="0.00247122347"/>
    </inertial>
  </link>
  <joint name="RR_knee_joint" type="revolute">
    <origin xyz="0 0 -0.342" rpy="0 0 0"/>
    <parent link="RR_thigh"/>
    <child link="RR_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.6" effort="240.611" velocity="27.6"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RR_shank">
    <inertial>
      <origin xyz="-0.0245681531 0.00401722953 -0.0489156707" rpy="0 0 0"/>
      <mass value="0.90194"/>
      <inertia ixx="0.0205233339" ixy="-0.00136361779" ixz="0.00327862235" iyy="0.0244404838" iyz="-0.00050103615" izz="0.00500773867"/>
    </inertial>
  </link>
  <joint name="RR_foot_fixed" type="fixed">
    <origin xyz="0 0 -0.345" rpy="0 0 0"/>
    <parent link="RR_shank"/>
    <child link="RR_foot"/>
  </joint>
  <link name="RR_foot">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="RL_abad_joint" type="revolute">
    <origin xyz="-0.3 0.128 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="RL_abad"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RL_abad">
    <inertial>
      <origin xyz="0 0.0594648767 -0.00337859507" rpy="0 0 0"/>
      <mass value="2.1453"/>
      <inertia ixx="0.000273877284" ixy="0" ixz="0" iyy="0.000247011605" iyz="2.35126271e-05" izz="0.000247365678"/>
    </inertial>
  </link>
  <joint name="RL_hip_joint" type="revolute">
    <origin xyz="0 0.045 0" rpy="0 0 0"/>
    <parent link="RL_abad"/>
    <child link="RL_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="208.542" velocity="31.9"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RL_thigh">
    <inertial>
      <origin xyz="0.000481415479 0.0202424898 -0.0666687882" rpy="0 0 0"/>
      <mass value="1.5712"/>
      <inertia ixx="0.012582632" ixy="-0.000396338581" ixz="-0.00126772827" iyy="0.0115850803" iyz="-0.00224987081" izz="0.00247122347"/>
    </inertial>
  </link>
  <joint name="RL_knee_joint" type="fixed">
    <origin xyz="0 0 -0.342" rpy="0 0 0"/>
    <parent link="RL_thigh"/>
    <child link="RL_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.6" effort="240.611" velocity="27.6"/>
    <dynamics damping="0.1" friction="1.0"/>
  </joint>
  <link name="RL_shank">
    <inertial>
      <origin xyz="-0.0245681531 -0.00401722953 -0.0489156707" rpy="0 0 0"/>
      <mass value="0.90194"/>
      <inertia ixx="0.0205233339" ixy="0.00136361779" ixz="0.00327862235" iyy="0.0244404838" iyz="0.00050103615" izz="0.00500773867"/>
    </inertial>
  </link>
  <joint name="RL_foot_fixed" type="fixed">
    <origin xyz="0 0 -0.345" rpy="0 0 0"/>
    <parent link="RL_shank"/>
    <child link="RL_foot"/>
  </joint>
  <link name="RL_foot">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
</robot>
