# Clearpath Husky A200 (skid-steer), from Clearpath's published specifications:
# 990 x 670 x 390 mm, 130 mm ground clearance, wheel radius 0.165 m, 1.0 m/s top speed.
name: husky
kind: skid_steer
urdf: husky.urdf             # beside this file: body, contacts, sensor mounts
base_link: base_link
lidars:                      # each a URDF link; its mount comes from the joint chain;
                             # echoes under min_intensity (VLP-16 reflectivity: dust, fog) are dropped
  - {frame: velodyne, model: vlp16, min_intensity: 5}
limits:
  max_speed_mps: 1.0
  max_accel_mps2: 1.0
  max_yaw_rate_degps: 90
  max_tilt_deg: 25
  max_step_m: 0.10
  min_turn_radius_m: 0.0
track_width_factor: 1.875    # effective over geometric track width (skid in turns): husky_control's
                             # wheel_separation_multiplier
can:                         # the drives Talus masters (CiA 402). The stock A200 runs its own
                             # motor controller; these are a CiA 402 retrofit's, as the
                             # simulator emulates them: 4096-count encoders, 50:1 gearboxes
                             # (1.0 m/s = 2894 rpm at the motor)
  bus: virtual:husky         # socketcan:can0 on the robot, slcan:/dev/ttyACM0 on a bench
  drives:
    - {name: left, node_id: 1, wheel: left, velocity_unit: rpm, counts_per_rev: 4096, gear_ratio: 50}
    - {name: right, node_id: 2, wheel: right, velocity_unit: rpm, counts_per_rev: 4096, gear_ratio: 50, polarity: -1}
