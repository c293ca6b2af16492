# Open flat ground, a goal 40 m straight ahead: the fault-injection tests' world, where
# what happens is the fault's doing and not the terrain's.
name: open_run
seed: 1
resolution_m: 0.05
time_limit_s: 120
extent: {size_x_m: 50, size_y_m: 12}
terrain: {type: flat}
start: {x_m: 3, y_m: 6, yaw_deg: 0}
goals:
  - {x_m: 43, y_m: 6}
drive:
  - {duration_s: 40, speed_mps: 1.0}
