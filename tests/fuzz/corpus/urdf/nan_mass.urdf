<robot name="nan"><link name="trunk"><inertial><origin xyz="0 0 nan"/><mass value="nan"/><inertia ixx="inf" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link></robot>
