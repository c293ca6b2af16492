# A 23 degree ramp across the way up to a plateau with the goal on it: within the Husky's
# 25 degree tilt limit, but within the health monitor's 5 degree margin of it
# (tip_margin_deg). Its foot at x = 10, 4 m long (1.7 m high), then the plateau.
name: lean_ramp
seed: 1
resolution_m: 0.05
time_limit_s: 90
extent: {size_x_m: 30, size_y_m: 12}
terrain: {type: flat}
start: {x_m: 3, y_m: 6, yaw_deg: 0}
goals:
  - {x_m: 20, y_m: 6}
drive:
  - {duration_s: 17, speed_mps: 1.0}
features:
  - {type: ramp, x_m: 10, y_m: 6, yaw_deg: 0, length_m: 4, width_m: 12, angle_deg: 23, landing_m: 12}
