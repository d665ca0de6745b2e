<robot name="cycle"><link name="root"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="b"/><link name="c"/>
<joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
<joint name="cb" type="fixed"><parent link="c"/><child link="b"/></joint></robot>
