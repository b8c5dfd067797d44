<?xml version="1.0"?>
<!-- the same with a light intermediate link: two hinges and three bodies -->
<robot name="two-axis-hinges">
<link name="base"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
<link name="mid"><inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>
<link name="leg"><inertial><origin xyz="0 0 0.1"/><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0001"/></inertial><collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.01" length="0.2"/></geometry></collision></link>
<joint name="j1" type="revolute"><parent link="base"/><child link="mid"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="5" velocity="3"/></joint>
<joint name="j2" type="revolute"><parent link="mid"/><child link="leg"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="5" velocity="3"/></joint>
</robot>
