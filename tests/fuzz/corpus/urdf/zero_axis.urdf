<robot name="axis"><link name="world"/><joint name="p" type="revolute"><parent link="world"/><child link="bob"/><axis xyz="0 0 0"/><limit lower="1" upper="-1" effort="10" velocity="10"/></joint>
<link name="bob"><inertial><origin xyz="0 0 -1"/><mass value="1"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link></robot>
