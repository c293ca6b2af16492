# Trap: a field of 250 thin poles (2 to 5 cm radius, 1.5 m high) 1.5 m apart or more,
# filling the world's width between the start and the goal: no way round, only through.
name: pole_field
seed: 1
resolution_m: 0.05
time_limit_s: 120
extent: {size_x_m: 54, size_y_m: 24}
terrain: {type: flat}
start: {x_m: 2, y_m: 12, yaw_deg: 0}
goals:
  - {x_m: 52, y_m: 12}
drive:
  - {duration_s: 100, speed_mps: 0.5}
features:
  - type: clutter
    x_m: 27
    y_m: 12
    size_x_m: 44
    size_y_m: 24
    count: 250
    radius_min_m: 0.02
    radius_max_m: 0.05
    height_min_m: 1.5
    height_max_m: 1.5
    min_gap_m: 1.5
