# Recovery: the robot set down in the middle of a pen of 2 m walls with no way out, 8 m by
# 5 m inside (its walls beyond the lidars' 2 m blind radius), its goal 10 m east, beyond. No way leads
# from where it stands: the health monitor climbs the no-route ladder (clear the maps,
# then follow a wall, twice) and, every recovery tried, stops the robot safely.
name: boxed_in
seed: 1
resolution_m: 0.05
time_limit_s: 120
extent: {size_x_m: 20, size_y_m: 10}
terrain: {type: flat}
start: {x_m: 5, y_m: 5, yaw_deg: 0}
goals:
  - {x_m: 15, y_m: 5}
drive:
  - {duration_s: 20, speed_mps: 0.5}   # 10 m, through the pen's wall: scripted, a collision
features:
  - {type: wall, from_m: [0.85, 2.35], to_m: [9.15, 2.35], height_m: 2, thickness_m: 0.3}
  - {type: wall, from_m: [0.85, 7.65], to_m: [9.15, 7.65], height_m: 2, thickness_m: 0.3}
  - {type: wall, from_m: [0.85, 2.35], to_m: [0.85, 7.65], height_m: 2, thickness_m: 0.3}
  - {type: wall, from_m: [9.15, 2.35], to_m: [9.15, 7.65], height_m: 2, thickness_m: 0.3}
