<?xml version="1.0"?>
<!-- A small test robot with <mimic> joints: a wrist, a prismatic finger leader, a mirrored
     finger that mimics it (its joint's name sorts first, so its body comes before the leader's),
     and a fingertip on the leader's finger that mimics the mirrored finger (a mimic of a mimic,
     on its leader's own chain). Off-axis joints and off-diagonal inertias. -->
<robot name="mimic_gripper">
  <link name="base">
    <inertial>
      <origin xyz="0.01 -0.02 0.03" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.05" ixy="0.002" ixz="-0.001" iyy="0.04" iyz="0.003" izz="0.03"/>
    </inertial>
    <collision>
      <geometry><box size="0.2 0.15 0.1"/></geometry>
    </collision>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0.05 0.0 0.01" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0.0002" iyy="0.003" iyz="-0.0001" izz="0.0025"/>
    </inertial>
  </link>
  <link name="finger">
    <inertial>
      <origin xyz="0.03 0.01 0.0" rpy="0.2 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.00025"/>
    </inertial>
  </link>
  <link name="mirror_finger">
    <inertial>
      <origin xyz="0.03 -0.01 0.0" rpy="0 0.1 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.00035" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <link name="tip">
    <inertial>
      <origin xyz="0.015 0.0 0.005" rpy="0 0 0.3"/>
      <mass value="0.1"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00006" iyz="0" izz="0.00007"/>
    </inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="base"/><child link="palm"/>
    <origin xyz="0.1 0 0" rpy="0.1 0.2 0.3"/>
    <axis xyz="0.2 1 0.1"/>
    <limit lower="-2" upper="2" velocity="3" effort="20"/>
  </joint>
  <joint name="b_finger" type="prismatic">
    <parent link="palm"/><child link="finger"/>
    <origin xyz="0.08 0.02 0" rpy="0 0 0.2"/>
    <axis xyz="0.1 1 0"/>
    <limit lower="-0.5" upper="0.5" velocity="1" effort="30"/>
  </joint>
  <joint name="a_mirror" type="prismatic">
    <parent link="palm"/><child link="mirror_finger"/>
    <origin xyz="0.08 -0.02 0" rpy="0 0 -0.2"/>
    <axis xyz="0 1 0.1"/>
    <limit lower="-0.5" upper="0.5" velocity="1" effort="30"/>
    <mimic joint="b_finger" multiplier="-1.0" offset="0.01"/>
  </joint>
  <joint name="c_tip" type="revolute">
    <parent link="finger"/><child link="tip"/>
    <origin xyz="0.06 0.0 0.0" rpy="0.3 0 0"/>
    <axis xyz="1 0.2 0.3"/>
    <limit lower="-1.2" upper="1.2" velocity="4" effort="5"/>
    <mimic joint="a_mirror" multiplier="2.0" offset="0.1"/>
  </joint>
</robot>
