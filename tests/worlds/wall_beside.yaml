# The robot starts 0.2 m from a wall on its left (the Husky's side at y = 5.335, the wall's
# face at y = 5.55, 2 m high, 0.3 m thick) with the goal 8 m behind it. Turning on the spot
# there sweeps its corners through the wall; its lidar, 0.55 m up, meets the wall no lower
# than 0.4 m, inside the radius where no beam reaches the ground.
name: wall_beside
seed: 1
resolution_m: 0.05
time_limit_s: 60
extent: {size_x_m: 20, size_y_m: 10}
terrain: {type: flat}
start: {x_m: 10, y_m: 5, yaw_deg: 0}
goals:
  - {x_m: 2, y_m: 5}
drive:
  - {duration_s: 10, speed_mps: 0.5}   # 5 m ahead, along the wall
features:
  - {type: wall, from_m: [3, 5.7], to_m: [17, 5.7], height_m: 2, thickness_m: 0.3}
