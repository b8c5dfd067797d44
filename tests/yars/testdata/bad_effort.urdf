<?xml version="1.0"?>
<robot name="nolimit">
<link name="base"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
<link name="pole"><inertial><origin xyz="0 0 0.1"/><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0001"/></inertial><collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.01" length="0.2"/></geometry></collision></link>
<joint name="hinge" type="revolute"><parent link="base"/><child link="pole"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="0" velocity="3"/></joint>
</robot>
