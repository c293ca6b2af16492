# Boston Dynamics Spot class quadruped: body 1.1 x 0.5 m, 1.6 m/s, steps up to 0.3 m,
# stairs, sideways walking.
name: spot
kind: legged
urdf: spot.urdf             # beside this file: body, contacts, sensor mounts
base_link: body
lidars:                      # each a URDF link; its mount comes from the joint chain;
                             # echoes under min_intensity (VLP-16 reflectivity: dust, fog) are dropped
  - {frame: velodyne, model: vlp16, min_intensity: 5}
limits:
  max_speed_mps: 1.6
  max_accel_mps2: 1.5
  max_yaw_rate_degps: 90
  max_tilt_deg: 30
  max_step_m: 0.30
  min_turn_radius_m: 0.0
