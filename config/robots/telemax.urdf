<?xml version="1.0"?>
<!-- telerob Telemax PRO class tracked robot, written for Talus from published figures:
     1.10 x 0.46 m on its tracks, 0.60 m body, 0.12 m ground clearance. Each track is
     modelled by its four road wheels (radius 0.10 m, track centres 0.38 m apart), which
     are where it meets the ground; the flippers are not modelled. Two lidars: a VLP-16 on
     top and one at the front pitched 20 degrees down to see the ground close ahead (stairs,
     drops). base_link sits at axle height. -->
<robot name="telemax">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.32" rpy="0 0 0"/>
      <geometry><box size="0.90 0.30 0.60"/></geometry>
    </collision>
  </link>
  <link name="left_road_wheel_0">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="left_road_wheel_0_joint" type="continuous">
    <parent link="base_link"/><child link="left_road_wheel_0"/>
    <origin xyz="0.45 0.19 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="left_road_wheel_1">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="left_road_wheel_1_joint" type="continuous">
    <parent link="base_link"/><child link="left_road_wheel_1"/>
    <origin xyz="0.15 0.19 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="left_road_wheel_2">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="left_road_wheel_2_joint" type="continuous">
    <parent link="base_link"/><child link="left_road_wheel_2"/>
    <origin xyz="-0.15 0.19 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="left_road_wheel_3">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="left_road_wheel_3_joint" type="continuous">
    <parent link="base_link"/><child link="left_road_wheel_3"/>
    <origin xyz="-0.45 0.19 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_road_wheel_0">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="right_road_wheel_0_joint" type="continuous">
    <parent link="base_link"/><child link="right_road_wheel_0"/>
    <origin xyz="0.45 -0.19 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_road_wheel_1">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="right_road_wheel_1_joint" type="continuous">
    <parent link="base_link"/><child link="right_road_wheel_1"/>
    <origin xyz="0.15 -0.19 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_road_wheel_2">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="right_road_wheel_2_joint" type="continuous">
    <parent link="base_link"/><child link="right_road_wheel_2"/>
    <origin xyz="-0.15 -0.19 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_road_wheel_3">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="right_road_wheel_3_joint" type="continuous">
    <parent link="base_link"/><child link="right_road_wheel_3"/>
    <origin xyz="-0.45 -0.19 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>

  <link name="top_lidar">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.0515" length="0.0717"/></geometry></collision>
  </link>
  <joint name="top_lidar_joint" type="fixed">
    <parent link="base_link"/><child link="top_lidar"/>
    <origin xyz="0.1 0 0.70" rpy="0 0 0"/>
  </joint>
  <link name="front_lidar">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.0515" length="0.0717"/></geometry></collision>
  </link>
  <joint name="front_lidar_joint" type="fixed">
    <parent link="base_link"/><child link="front_lidar"/>
    <origin xyz="0.50 0 0.45" rpy="0 0.3490659 0"/>
  </joint>
</robot>
