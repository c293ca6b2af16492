# Telemax-class tracked robot (telerob Telemax PRO class): tracks with flippers, stair
# capable (45 deg stairs, 0.5 m steps with flippers), 1.1 m/s.
name: telemax
kind: tracked
urdf: telemax.urdf             # beside this file: body, contacts, sensor mounts
base_link: base_link
lidars:                      # each a URDF link; its mount comes from the joint chain;
                             # echoes under min_intensity (VLP-16 reflectivity: dust, fog) are dropped
  - {frame: top_lidar, model: vlp16, min_intensity: 5}
  - {frame: front_lidar, model: vlp16, min_intensity: 5}
settling: stair             # tracks bridge steps: judge the contact envelopes, not the mean plane
limits:
  max_speed_mps: 1.1
  max_accel_mps2: 0.8
  max_yaw_rate_degps: 60
  max_tilt_deg: 45
  max_step_m: 0.40
  min_turn_radius_m: 0.0
