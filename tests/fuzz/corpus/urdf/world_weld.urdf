<robot name="weld"><link name="world"/><joint name="w" type="fixed"><origin xyz="0 0 1" rpy="0 0.1 0"/><parent link="world"/><child link="base"/></joint>
<link name="base"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="j1" type="continuous"><origin xyz="0 0 0.1"/><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/><dynamics damping="0.1" friction="0.2"/></joint>
<link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
<collision><origin xyz="1 0 0"/><geometry><sphere radius="0.05"/></geometry></collision></link></robot>
