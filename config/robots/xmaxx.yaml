# Traxxas X-Maxx class Ackermann car (1/5 scale): 0.78 x 0.52 m, wheelbase 0.51 m,
# 22 m/s top speed, steering about +/-30 deg.
name: xmaxx
kind: ackermann
urdf: xmaxx.urdf             # beside this file: body, contacts, sensor mounts
base_link: base_link
lidars:                      # each a URDF link; its mount comes from the joint chain;
                             # echoes under min_intensity (VLP-16 reflectivity: dust, fog) are dropped
  - {frame: velodyne, model: vlp16, min_intensity: 5}
limits:
  max_speed_mps: 22.0
  max_accel_mps2: 4.0
  max_yaw_rate_degps: 120
  max_tilt_deg: 20
  max_step_m: 0.06
  min_turn_radius_m: 0.9
can:                         # the traction motor behind the centre differential (CiA 402,
                             # 0.1 rpm units); the steering servo is not on CAN
  bus: virtual:xmaxx
  drives:
    - {name: traction, node_id: 1, wheel: traction, velocity_unit: 0.1rpm, counts_per_rev: 4096, gear_ratio: 8}
