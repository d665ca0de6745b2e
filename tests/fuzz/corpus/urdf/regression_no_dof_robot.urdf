<robot name="weld"><link name="world"/><joint name="w" type="fixed"><origin xyz="0 0 1" rpy="0 0.1 0"/><parent link="world"/><child link="base"/></joint>
<link name="base"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
<collision><origin xyz="1 0 0"/><geometry><sphere radius="0.05"/></geometry></collision></link></robot>
