# A wall across the way to the goal with a 3.5 m gap at its north end: 0.3 m thick, 2 m
# high, its face at x = 14.85, from y = 0 to 6.5. The scripted drive would hit it; the
# planned drive must find the gap.
name: wall_gap
seed: 1
resolution_m: 0.05
time_limit_s: 90
extent: {size_x_m: 30, size_y_m: 10}
terrain: {type: flat}
start: {x_m: 3, y_m: 5, yaw_deg: 0}
goals:
  - {x_m: 25, y_m: 5}
drive:
  - {duration_s: 44, speed_mps: 0.5}   # 22 m
features:
  - {type: wall, from_m: [15, 0], to_m: [15, 6.5], height_m: 2, thickness_m: 0.3}
