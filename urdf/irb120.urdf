<?xml version="1.0"?>
<!-- ABB IRB 120 (3 kg / 0.58 m), written for armplan from the public kinematic data:
     joint table and limits as in the ROS-Industrial description (ABB data sheet ROB0149EN_D),
     primitive collision shapes sized from the public mesh bounds (the forearm forked at the
     wrist, as the real one is). Metres, radians.
     Self-collision: adjacent links are disabled in irb120.srdf beside this file. -->
<robot name="abb_irb120">
  <material name="abb_orange"><color rgba="1.0 0.43 0.0 1.0"/></material>
  <material name="abb_white"><color rgba="0.9 0.9 0.9 1.0"/></material>
  <material name="abb_grey"><color rgba="0.35 0.35 0.35 1.0"/></material>
  <link name="base_link">
    <visual><origin xyz="0 0 0.083" rpy="0 0 0"/><geometry><box size="0.18 0.18 0.166"/></geometry><material name="abb_white"/></visual>
    <visual><origin xyz="-0.150 0 0.075" rpy="0 0 0"/><geometry><box size="0.122 0.12 0.15"/></geometry><material name="abb_white"/></visual>
    <collision><origin xyz="0 0 0.083" rpy="0 0 0"/><geometry><box size="0.18 0.18 0.166"/></geometry></collision>
    <collision><origin xyz="-0.150 0 0.075" rpy="0 0 0"/><geometry><box size="0.122 0.12 0.15"/></geometry></collision>
  </link>
  <link name="link_1">
    <visual><origin xyz="0 0 0.188" rpy="0 0 0"/><geometry><cylinder radius="0.108" length="0.066"/></geometry><material name="abb_orange"/></visual>
    <visual><origin xyz="0 0 0.287" rpy="0 0 0"/><geometry><box size="0.126 0.12 0.132"/></geometry><material name="abb_orange"/></visual>
    <collision><origin xyz="0 0 0.188" rpy="0 0 0"/><geometry><cylinder radius="0.108" length="0.066"/></geometry></collision>
    <collision><origin xyz="0 0 0.287" rpy="0 0 0"/><geometry><box size="0.126 0.12 0.132"/></geometry></collision>
  </link>
  <link name="link_2">
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.072" length="0.22"/></geometry><material name="abb_orange"/></visual>
    <visual><origin xyz="0 0 0.135" rpy="0 0 0"/><geometry><box size="0.10 0.20 0.27"/></geometry><material name="abb_orange"/></visual>
    <visual><origin xyz="0 0 0.27" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.048" length="0.19"/></geometry><material name="abb_orange"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.072" length="0.22"/></geometry></collision>
    <collision><origin xyz="0 0 0.135" rpy="0 0 0"/><geometry><box size="0.10 0.20 0.27"/></geometry></collision>
    <collision><origin xyz="0 0 0.27" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.048" length="0.19"/></geometry></collision>
  </link>
  <link name="link_3">
    <visual><origin xyz="0.033 0 0.07" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.07" length="0.244"/></geometry><material name="abb_orange"/></visual>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.116"/></geometry><material name="abb_orange"/></visual>
    <collision><origin xyz="0.033 0 0.07" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.07" length="0.244"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.116"/></geometry></collision>
  </link>
  <link name="link_4">
    <!-- forearm tube ending 0.062 m short of joint 5, then a fork whose prongs hold link_5:
         the flange passes between them, so joint 5 swings through its whole range -->
    <visual><origin xyz="0.1945 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.065" length="0.091"/></geometry><material name="abb_orange"/></visual>
    <visual><origin xyz="0.290 0.045 0" rpy="0 0 0"/><geometry><box size="0.100 0.015 0.080"/></geometry><material name="abb_orange"/></visual>
    <visual><origin xyz="0.290 -0.045 0" rpy="0 0 0"/><geometry><box size="0.100 0.015 0.080"/></geometry><material name="abb_orange"/></visual>
    <collision><origin xyz="0.1945 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.065" length="0.091"/></geometry></collision>
    <collision><origin xyz="0.290 0.045 0" rpy="0 0 0"/><geometry><box size="0.100 0.015 0.080"/></geometry></collision>
    <collision><origin xyz="0.290 -0.045 0" rpy="0 0 0"/><geometry><box size="0.100 0.015 0.080"/></geometry></collision>
  </link>
  <link name="link_5">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.132 0.07 0.082"/></geometry><material name="abb_orange"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.132 0.07 0.082"/></geometry></collision>
  </link>
  <link name="link_6">
    <visual><origin xyz="-0.0065 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.013"/></geometry><material name="abb_grey"/></visual>
    <collision><origin xyz="-0.0065 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.013"/></geometry></collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/><child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.87979" upper="2.87979" effort="0" velocity="4.36332"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/><child link="link_2"/>
    <origin xyz="0 0 0.29" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.91986" upper="1.91986" effort="0" velocity="4.36332"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/><child link="link_3"/>
    <origin xyz="0 0 0.27" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.91986" upper="1.22173" effort="0" velocity="4.36332"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/><child link="link_4"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-2.79253" upper="2.79253" effort="0" velocity="5.58505"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/><child link="link_5"/>
    <origin xyz="0.302 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="2.094395" effort="0" velocity="5.58505"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/><child link="link_6"/>
    <origin xyz="0.072 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-6.98132" upper="6.98132" effort="0" velocity="7.33038"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <parent link="link_6"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/><child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
