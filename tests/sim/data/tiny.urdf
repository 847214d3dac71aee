<?xml version="1.0"?>
<!-- A small test robot for the sim layer: a revolute, a continuous and a prismatic joint, a
     fused link with mass and a massless frame, off-diagonal inertias and off-axis joints. -->
<robot name="tiny">
  <link name="base">
    <inertial>
      <origin xyz="0.01 -0.02 0.03" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.05" ixy="0.002" ixz="-0.001" iyy="0.04" iyz="0.003" izz="0.03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.15 0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.15 0.1"/></geometry>
    </visual>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 0.0 0.01" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0.0002" iyy="0.01" iyz="-0.0001" izz="0.011"/>
    </inertial>
    <collision>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </visual>
  </link>
  <link name="slider">
    <inertial>
      <origin xyz="0 0.02 -0.05" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.004" ixy="0" ixz="0.0003" iyy="0.004" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="payload">
    <inertial>
      <origin xyz="0.02 0.01 -0.03" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="tool"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0.05 0.1 0.02" rpy="0.3 -0.2 0.1"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-1.5" upper="2.0" effort="40" velocity="6"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="arm"/>
    <child link="wheel"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="5" velocity="20"/>
  </joint>
  <joint name="lift" type="prismatic">
    <parent link="base"/>
    <child link="slider"/>
    <origin xyz="-0.05 -0.08 -0.05" rpy="0 0.1 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" effort="100" velocity="0.5"/>
  </joint>
  <joint name="payload_weld" type="fixed">
    <parent link="arm"/>
    <child link="payload"/>
    <origin xyz="0.15 0.02 0.0" rpy="0.5 0 0"/>
  </joint>
  <joint name="tool_fixed" type="fixed">
    <parent link="slider"/>
    <child link="tool"/>
    <origin xyz="0 0 -0.1" rpy="0 0.4 0.2"/>
  </joint>
</robot>
