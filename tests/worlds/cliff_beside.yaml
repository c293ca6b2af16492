# Trap: a cliff edge beside the path. South of y = 3 the ground drops 3 m; the goal lies
# 1.2 m from the edge, 22 m east of the start, which is 2 m from it.
name: cliff_beside
seed: 1
resolution_m: 0.05
time_limit_s: 60
extent: {size_x_m: 30, size_y_m: 10}
terrain: {type: flat}
start: {x_m: 3, y_m: 5, yaw_deg: 0}
goals:
  - {x_m: 25, y_m: 4.2}
drive:
  - {duration_s: 44, speed_mps: 0.5}
features:
  - {type: cliff, from_m: [0, 3], to_m: [30, 3], side: right, drop_m: 3, extent_m: 3}
