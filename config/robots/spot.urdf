<?xml version="1.0"?>
<!-- Boston Dynamics Spot class quadruped, written for Talus from published figures: body
     1.10 x 0.50 x 0.20 m, hips 0.60 m apart fore and aft and 0.40 m across. The legs are
     drawn at the nominal stance with every joint at zero, so that the model at zero joint
     positions stands with the body 0.35 m above the ground. A VLP-16 on the back, 0.70 m
     above the ground. -->
<robot name="spot">
  <link name="body">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.10 0.50 0.20"/></geometry>
    </collision>
  </link>
  <link name="front_left_hip"/>
  <joint name="front_left_hip_joint" type="revolute">
    <parent link="body"/><child link="front_left_hip"/>
    <origin xyz="0.3 0.2 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="45" velocity="10"/>
  </joint>
  <link name="front_left_upper_leg"/>
  <joint name="front_left_shoulder_joint" type="revolute">
    <parent link="front_left_hip"/><child link="front_left_upper_leg"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="2.3" effort="45" velocity="10"/>
  </joint>
  <link name="front_left_lower_leg">
    <collision><origin xyz="0 0 -0.20" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="front_left_knee_joint" type="revolute">
    <parent link="front_left_upper_leg"/><child link="front_left_lower_leg"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="-0.25" effort="115" velocity="10"/>
  </joint>
  <link name="front_right_hip"/>
  <joint name="front_right_hip_joint" type="revolute">
    <parent link="body"/><child link="front_right_hip"/>
    <origin xyz="0.3 -0.2 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="45" velocity="10"/>
  </joint>
  <link name="front_right_upper_leg"/>
  <joint name="front_right_shoulder_joint" type="revolute">
    <parent link="front_right_hip"/><child link="front_right_upper_leg"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="2.3" effort="45" velocity="10"/>
  </joint>
  <link name="front_right_lower_leg">
    <collision><origin xyz="0 0 -0.20" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="front_right_knee_joint" type="revolute">
    <parent link="front_right_upper_leg"/><child link="front_right_lower_leg"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="-0.25" effort="115" velocity="10"/>
  </joint>
  <link name="rear_left_hip"/>
  <joint name="rear_left_hip_joint" type="revolute">
    <parent link="body"/><child link="rear_left_hip"/>
    <origin xyz="-0.3 0.2 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="45" velocity="10"/>
  </joint>
  <link name="rear_left_upper_leg"/>
  <joint name="rear_left_shoulder_joint" type="revolute">
    <parent link="rear_left_hip"/><child link="rear_left_upper_leg"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="2.3" effort="45" velocity="10"/>
  </joint>
  <link name="rear_left_lower_leg">
    <collision><origin xyz="0 0 -0.20" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="rear_left_knee_joint" type="revolute">
    <parent link="rear_left_upper_leg"/><child link="rear_left_lower_leg"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="-0.25" effort="115" velocity="10"/>
  </joint>
  <link name="rear_right_hip"/>
  <joint name="rear_right_hip_joint" type="revolute">
    <parent link="body"/><child link="rear_right_hip"/>
    <origin xyz="-0.3 -0.2 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="45" velocity="10"/>
  </joint>
  <link name="rear_right_upper_leg"/>
  <joint name="rear_right_shoulder_joint" type="revolute">
    <parent link="rear_right_hip"/><child link="rear_right_upper_leg"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="2.3" effort="45" velocity="10"/>
  </joint>
  <link name="rear_right_lower_leg">
    <collision><origin xyz="0 0 -0.20" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="rear_right_knee_joint" type="revolute">
    <parent link="rear_right_upper_leg"/><child link="rear_right_lower_leg"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="-0.25" effort="115" velocity="10"/>
  </joint>

  <link name="velodyne">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.0515" length="0.0717"/></geometry></collision>
  </link>
  <joint name="velodyne_joint" type="fixed">
    <parent link="body"/><child link="velodyne"/>
    <origin xyz="0.2 0 0.25" rpy="0 0 0"/>
  </joint>
</robot>
