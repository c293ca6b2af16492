# Trap: the goal directly behind the robot in a corridor. A 3 m wide tunnel runs east
# from x = 2 to 28; the robot starts at x = 20 facing east and the goal is at x = 8, so
# every first motion leads away from it and the robot must turn round within the walls.
name: goal_behind
seed: 1
resolution_m: 0.05
time_limit_s: 60
extent: {size_x_m: 30, size_y_m: 8}
terrain: {type: flat}
start: {x_m: 20, y_m: 4, yaw_deg: 0}
goals:
  - {x_m: 8, y_m: 4}
drive:
  - {duration_s: 20, speed_mps: 0.5}
features:
  - {type: tunnel, points_m: [[2, 4], [28, 4]], width_m: 3, height_m: 3}
