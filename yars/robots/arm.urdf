<?xml version="1.0"?>
<!-- A tiny second robot for tests: a heavy box base with one hinged arm (a cylinder pointing up)
     and a spherical tip that carries a contact sensor (arm.yaml). Positive "shoulder" tilts the arm
     towards +x. -->
<robot name="arm">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="7.083333e-03" ixy="0" ixz="0" iyy="7.083333e-03" iyz="0" izz="1.333333e-02"/>
    </inertial>
    <collision><geometry><box size="0.2 0.2 0.05"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="0.2"/>
      <inertia ixx="1.511250e-03" ixy="0" ixz="0" iyy="1.511250e-03" iyz="0" izz="2.250000e-05"/>
    </inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.015" length="0.3"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.04"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="2.0" velocity="3.0"/>
  </joint>
  <link name="tip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.333333e-06" ixy="0" ixz="0" iyy="1.333333e-06" iyz="0" izz="1.333333e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="tip_mount" type="fixed">
    <parent link="arm"/><child link="tip"/>
    <origin xyz="0 0 0.3"/>
  </joint>
</robot>
