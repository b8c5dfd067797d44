<?xml version="1.0"?>
<!-- Simulated Sony Aibo ERS-7 after the thesis (Table 2.1): trunk, head, per leg a thigh (box) and a
     lower leg (capped cylinder, see aibo.yaml capsule_links) with a spherical paw. x forward, y left,
     z up; all joint angles 0 = legs straight down (standing posture). Geometry, limits and sign
     conventions: docs/robot.md. Motor 1 and 2 of a leg share the shoulder pivot; the massless
     <leg>_shoulder link between them makes yars fuse them into one universal joint.
     Limits: command range = ERS-7 software limits (Sony / Tekkotsu ERS7Info.h outputRanges), motor 2
     = thesis -0.1745 .. 1.535 rad; effort 0.43 N m and velocity 286 deg/s = 4.9916 rad/s (thesis 2.4.2). -->
<robot name="aibo">
  <!-- Colours for viewers (isee replay); the physics ignores visual elements. -->
  <material name="aibo_white"><color rgba="0.94 0.94 0.91 1"/></material>
  <material name="aibo_silver"><color rgba="0.78 0.79 0.82 1"/></material>
  <material name="aibo_grey"><color rgba="0.55 0.57 0.62 1"/></material>
  <material name="aibo_paw"><color rgba="0.22 0.23 0.26 1"/></material>
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="1.350000e-03" ixy="0" ixz="0" iyy="5.083333e-03" iyz="0" izz="5.083333e-03"/>
    </inertial>
    <collision><geometry><box size="0.23 0.09 0.09"/></geometry></collision>
    <visual><geometry><box size="0.23 0.09 0.09"/></geometry><material name="aibo_white"/></visual>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="3.883333e-05" ixy="0" ixz="0" iyy="1.066667e-04" iyz="0" izz="1.241667e-04"/>
    </inertial>
    <collision><geometry><box size="0.12 0.065 0.04"/></geometry></collision>
    <visual><geometry><box size="0.12 0.065 0.04"/></geometry><material name="aibo_white"/></visual>
  </link>
  <joint name="neck" type="fixed">
    <parent link="trunk"/><child link="head"/>
    <origin xyz="0.175 0 0.03"/>
  </joint>
  <!-- rf: fore leg, right -->
  <link name="rf_shoulder"/>
  <joint name="rf1" type="revolute">
    <parent link="trunk"/><child link="rf_shoulder"/>
    <origin xyz="0.065 -0.0625 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0071" upper="2.2689" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="rf_thigh">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.08"/>
      <inertia ixx="4.866667e-05" ixy="0" ixz="0" iyy="5.333333e-05" iyz="0" izz="1.666667e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.03 0.08"/></geometry></collision>
    <visual><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.03 0.08"/></geometry><material name="aibo_silver"/></visual>
  </link>
  <joint name="rf2" type="revolute">
    <parent link="rf_shoulder"/><child link="rf_thigh"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.1745" upper="1.5350" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="rf_lower">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.075"/>
      <inertia ixx="3.630000e-05" ixy="0" ixz="0" iyy="3.630000e-05" iyz="0" izz="1.380000e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><cylinder radius="0.02" length="0.04"/></geometry></collision>
    <visual><origin xyz="0 0 -0.04"/><geometry><cylinder radius="0.02" length="0.04"/></geometry><material name="aibo_grey"/></visual>
  </link>
  <joint name="rf3" type="revolute">
    <parent link="rf_thigh"/><child link="rf_lower"/>
    <origin xyz="0 0 -0.08"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.4363" upper="2.1293" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="rf_paw">
    <collision><geometry><sphere radius="0.017"/></geometry></collision>
    <visual><geometry><sphere radius="0.017"/></geometry><material name="aibo_paw"/></visual>
  </link>
  <joint name="rf_paw_mount" type="fixed">
    <parent link="rf_lower"/><child link="rf_paw"/>
    <origin xyz="0 0 -0.07"/>
  </joint>
  <!-- rh: hind leg, right -->
  <link name="rh_shoulder"/>
  <joint name="rh1" type="revolute">
    <parent link="trunk"/><child link="rh_shoulder"/>
    <origin xyz="-0.065 -0.0625 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2689" upper="2.0071" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="rh_thigh">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.08"/>
      <inertia ixx="4.866667e-05" ixy="0" ixz="0" iyy="5.333333e-05" iyz="0" izz="1.666667e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.03 0.08"/></geometry></collision>
    <visual><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.03 0.08"/></geometry><material name="aibo_silver"/></visual>
  </link>
  <joint name="rh2" type="revolute">
    <parent link="rh_shoulder"/><child link="rh_thigh"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.1745" upper="1.5350" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="rh_lower">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.075"/>
      <inertia ixx="3.630000e-05" ixy="0" ixz="0" iyy="3.630000e-05" iyz="0" izz="1.380000e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><cylinder radius="0.02" length="0.04"/></geometry></collision>
    <visual><origin xyz="0 0 -0.04"/><geometry><cylinder radius="0.02" length="0.04"/></geometry><material name="aibo_grey"/></visual>
  </link>
  <joint name="rh3" type="revolute">
    <parent link="rh_thigh"/><child link="rh_lower"/>
    <origin xyz="0 0 -0.08"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.4363" upper="2.1293" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="rh_paw">
    <collision><geometry><sphere radius="0.017"/></geometry></collision>
    <visual><geometry><sphere radius="0.017"/></geometry><material name="aibo_paw"/></visual>
  </link>
  <joint name="rh_paw_mount" type="fixed">
    <parent link="rh_lower"/><child link="rh_paw"/>
    <origin xyz="0 0 -0.07"/>
  </joint>
  <!-- lh: hind leg, left -->
  <link name="lh_shoulder"/>
  <joint name="lh1" type="revolute">
    <parent link="trunk"/><child link="lh_shoulder"/>
    <origin xyz="-0.065 0.0625 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2689" upper="2.0071" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="lh_thigh">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.08"/>
      <inertia ixx="4.866667e-05" ixy="0" ixz="0" iyy="5.333333e-05" iyz="0" izz="1.666667e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.03 0.08"/></geometry></collision>
    <visual><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.03 0.08"/></geometry><material name="aibo_silver"/></visual>
  </link>
  <joint name="lh2" type="revolute">
    <parent link="lh_shoulder"/><child link="lh_thigh"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1745" upper="1.5350" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="lh_lower">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.075"/>
      <inertia ixx="3.630000e-05" ixy="0" ixz="0" iyy="3.630000e-05" iyz="0" izz="1.380000e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><cylinder radius="0.02" length="0.04"/></geometry></collision>
    <visual><origin xyz="0 0 -0.04"/><geometry><cylinder radius="0.02" length="0.04"/></geometry><material name="aibo_grey"/></visual>
  </link>
  <joint name="lh3" type="revolute">
    <parent link="lh_thigh"/><child link="lh_lower"/>
    <origin xyz="0 0 -0.08"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.4363" upper="2.1293" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="lh_paw">
    <collision><geometry><sphere radius="0.017"/></geometry></collision>
    <visual><geometry><sphere radius="0.017"/></geometry><material name="aibo_paw"/></visual>
  </link>
  <joint name="lh_paw_mount" type="fixed">
    <parent link="lh_lower"/><child link="lh_paw"/>
    <origin xyz="0 0 -0.07"/>
  </joint>
  <!-- lf: fore leg, left -->
  <link name="lf_shoulder"/>
  <joint name="lf1" type="revolute">
    <parent link="trunk"/><child link="lf_shoulder"/>
    <origin xyz="0.065 0.0625 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0071" upper="2.2689" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="lf_thigh">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.08"/>
      <inertia ixx="4.866667e-05" ixy="0" ixz="0" iyy="5.333333e-05" iyz="0" izz="1.666667e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.03 0.08"/></geometry></collision>
    <visual><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.03 0.08"/></geometry><material name="aibo_silver"/></visual>
  </link>
  <joint name="lf2" type="revolute">
    <parent link="lf_shoulder"/><child link="lf_thigh"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1745" upper="1.5350" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="lf_lower">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.075"/>
      <inertia ixx="3.630000e-05" ixy="0" ixz="0" iyy="3.630000e-05" iyz="0" izz="1.380000e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><cylinder radius="0.02" length="0.04"/></geometry></collision>
    <visual><origin xyz="0 0 -0.04"/><geometry><cylinder radius="0.02" length="0.04"/></geometry><material name="aibo_grey"/></visual>
  </link>
  <joint name="lf3" type="revolute">
    <parent link="lf_thigh"/><child link="lf_lower"/>
    <origin xyz="0 0 -0.08"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.4363" upper="2.1293" effort="0.43" velocity="4.9916"/>
  </joint>
  <link name="lf_paw">
    <collision><geometry><sphere radius="0.017"/></geometry></collision>
    <visual><geometry><sphere radius="0.017"/></geometry><material name="aibo_paw"/></visual>
  </link>
  <joint name="lf_paw_mount" type="fixed">
    <parent link="lf_lower"/><child link="lf_paw"/>
    <origin xyz="0 0 -0.07"/>
  </joint>
</robot>
