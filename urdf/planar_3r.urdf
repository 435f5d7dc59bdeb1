<?xml version="1.0"?>
<!-- planar 3R arm written by armplan: link lengths [1, 0.8, 0.5] m, link radius 0.05 m, parallel z joint axes -->
<robot name="planar_3r" version="1.2">
  <material name="base"><color rgba="0.3 0.3 0.3 1"/></material>
  <material name="link"><color rgba="0.2 0.45 0.8 1"/></material>
  <link name="base_link">
    <visual><origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry><material name="base"/></visual>
  </link>
  <link name="link_1">
    <visual><origin xyz="0.5 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/><geometry><cylinder radius="0.05" length="1.0"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0.5 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/><geometry><capsule radius="0.05" length="1.0"/></geometry></collision>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/><child link="link_1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="0" velocity="2.0"/>
  </joint>
  <link name="link_2">
    <visual><origin xyz="0.4 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/><geometry><cylinder radius="0.05" length="0.8"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0.4 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/><geometry><capsule radius="0.05" length="0.8"/></geometry></collision>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/><child link="link_2"/>
    <origin xyz="1.0 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="0" velocity="2.0"/>
  </joint>
  <link name="link_3">
    <visual><origin xyz="0.25 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/><geometry><cylinder radius="0.05" length="0.5"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0.25 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/><geometry><capsule radius="0.05" length="0.5"/></geometry></collision>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/><child link="link_3"/>
    <origin xyz="0.8 0.0 0.0" rpy="0.0 0.0 0.0"/><axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="0" velocity="2.0"/>
  </joint>
  <link name="tool0">
  </link>
  <joint name="joint_3-tool0" type="fixed">
    <parent link="link_3"/><child link="tool0"/>
    <origin xyz="0.5 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
