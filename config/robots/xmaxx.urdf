<?xml version="1.0"?>
<!-- Traxxas X-Maxx class Ackermann car (1/5 scale), written for Talus from published
     figures: 0.78 x 0.52 m, 0.10 m ground clearance, wheels of 0.10 m radius on a 0.44 m
     track and a 0.51 m wheelbase, front wheels on steering hinges. A VLP-16 on the roof,
     0.45 m above the ground. base_link sits at axle height, midway between the axles. -->
<robot name="xmaxx">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><box size="0.78 0.36 0.30"/></geometry>
    </collision>
  </link>

  <link name="left_rear_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="left_rear_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="left_rear_wheel"/>
    <origin xyz="-0.255 0.22 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_rear_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="right_rear_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="right_rear_wheel"/>
    <origin xyz="-0.255 -0.22 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>

  <link name="left_steering_hinge"/>
  <joint name="left_steering_joint" type="revolute">
    <parent link="base_link"/><child link="left_steering_hinge"/>
    <origin xyz="0.255 0.22 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.52" upper="0.52" effort="10" velocity="5"/>
  </joint>
  <link name="left_front_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="left_front_wheel_joint" type="continuous">
    <parent link="left_steering_hinge"/><child link="left_front_wheel"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="right_steering_hinge"/>
  <joint name="right_steering_joint" type="revolute">
    <parent link="base_link"/><child link="right_steering_hinge"/>
    <origin xyz="0.255 -0.22 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.52" upper="0.52" effort="10" velocity="5"/>
  </joint>
  <link name="right_front_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.10" length="0.08"/></geometry></collision>
  </link>
  <joint name="right_front_wheel_joint" type="continuous">
    <parent link="right_steering_hinge"/><child link="right_front_wheel"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>

  <link name="velodyne">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.0515" length="0.0717"/></geometry></collision>
  </link>
  <joint name="velodyne_joint" type="fixed">
    <parent link="base_link"/><child link="velodyne"/>
    <origin xyz="0.1 0 0.35" rpy="0 0 0"/>
  </joint>
</robot>
