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
track_width_factor: 1.5      # effective over geometric track width (skid in turns): an estimate
can:                         # one drive per track (CiA 402, cyclic synchronous velocity),
                             # counting encoder counts per second as EPOS4-class drives do
  bus: virtual:telemax
  drives:
    - {name: left_track, node_id: 1, wheel: left, velocity_unit: counts_per_s, counts_per_rev: 2048, gear_ratio: 100}
    - {name: right_track, node_id: 2, wheel: right, velocity_unit: counts_per_s, counts_per_rev: 2048, gear_ratio: 100, polarity: -1}
