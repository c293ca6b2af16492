# Deep mud across the straight way (4 m long, 5 m wide, slip 0.85), open ground round it:
# no layer sees mud, so the robot drives in; its wheels slip, the odometry says so, and the
# cells round it are marked for the cost to go, which then leads round the mud.
name: mud_detour
seed: 1
resolution_m: 0.05
time_limit_s: 180
extent: {size_x_m: 40, size_y_m: 16}
terrain: {type: flat}
start: {x_m: 3, y_m: 8, yaw_deg: 0}
goals:
  - {x_m: 35, y_m: 8}
drive:
  - {duration_s: 32, speed_mps: 1.0}
features:
  - {type: mud, x_m: 16, y_m: 8, size_x_m: 4, size_y_m: 5, slip: 0.85, sink_mps: 0.01}
