<?xml version="1.0"?>
<!-- Clearpath Husky A200 class skid-steer, written for Talus from Clearpath's published
     specifications: 990 x 670 x 390 mm overall, 130 mm ground clearance, wheels of
     0.165 m radius on a 0.555 m track and a 0.512 m wheelbase; a VLP-16 on a mast, its
     optical centre 0.55 m above the ground. base_link sits at axle height. -->
<robot name="husky">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><box size="0.99 0.57 0.26"/></geometry>
    </collision>
  </link>

  <link name="front_left_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.165" length="0.115"/></geometry></collision>
  </link>
  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="front_left_wheel"/>
    <origin xyz="0.256 0.2775 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="front_right_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.165" length="0.115"/></geometry></collision>
  </link>
  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="front_right_wheel"/>
    <origin xyz="0.256 -0.2775 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="rear_left_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.165" length="0.115"/></geometry></collision>
  </link>
  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="rear_left_wheel"/>
    <origin xyz="-0.256 0.2775 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="rear_right_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.165" length="0.115"/></geometry></collision>
  </link>
  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="rear_right_wheel"/>
    <origin xyz="-0.256 -0.2775 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>

  <link name="sensor_mast">
    <collision><origin xyz="0 0 0.08" rpy="0 0 0"/><geometry><box size="0.08 0.08 0.16"/></geometry></collision>
  </link>
  <joint name="sensor_mast_joint" type="fixed">
    <parent link="base_link"/><child link="sensor_mast"/>
    <origin xyz="0 0 0.225" rpy="0 0 0"/>
  </joint>
  <link name="velodyne">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.0515" length="0.0717"/></geometry></collision>
  </link>
  <joint name="velodyne_joint" type="fixed">
    <parent link="sensor_mast"/><child link="velodyne"/>
    <origin xyz="0 0 0.16" rpy="0 0 0"/>
  </joint>
</robot>
