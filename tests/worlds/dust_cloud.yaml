# Dust all round the start (0.15 echoes per metre of beam within 8 m): the Husky drives
# 1.5 m through it. Every echo the dust returns is dimmer than the lidar's minimum.
name: dust_cloud
seed: 1
resolution_m: 0.1
time_limit_s: 10
extent: {size_x_m: 20, size_y_m: 20}
terrain: {type: flat}
start: {x_m: 10, y_m: 10, yaw_deg: 0}
goals:
  - {x_m: 11.5, y_m: 10}
drive:
  - {duration_s: 3, speed_mps: 0.5}
features:
  - {type: dust, x_m: 10, y_m: 10, radius_m: 6, dust_density: 0.15}
  - {type: wall, from_m: [16, 4], to_m: [16, 16], height_m: 2, thickness_m: 0.3}
