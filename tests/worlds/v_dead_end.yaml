# Trap: a V-shaped dead end opening towards the robot, its apex on the straight line to
# the goal. Two walls 2 m high meet at (16, 10) from (10, 5) and (10, 15); the ways round
# are the 5 m beyond either arm. The robot starts at (3, 10) facing the V.
name: v_dead_end
seed: 1
resolution_m: 0.05
time_limit_s: 120
extent: {size_x_m: 30, size_y_m: 20}
terrain: {type: flat}
start: {x_m: 3, y_m: 10, yaw_deg: 0}
goals:
  - {x_m: 25, y_m: 10}
drive:
  - {duration_s: 44, speed_mps: 0.5}
features:
  - {type: wall, from_m: [10, 5], to_m: [16, 10], height_m: 2, thickness_m: 0.3}
  - {type: wall, from_m: [10, 15], to_m: [16, 10], height_m: 2, thickness_m: 0.3}
