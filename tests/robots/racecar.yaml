# The MIT RACECAR of ../shared/data/urdf/racecar.urdf (give it with --urdf): its URDF has
# no chassis collision, so its body box comes from here. Dimensions from the MIT RACECAR
# platform (Traxxas Rally 1/10 chassis): about 0.50 x 0.30 m.
name: racecar
kind: ackermann
urdf: racecar.urdf
base_link: base_link
body:
  length_m: 0.50
  width_m: 0.30
  height_m: 0.15
  ground_clearance_m: 0.04
lidars:
  - {frame: laser, model: vlp16}
limits:
  max_speed_mps: 3.0
  max_accel_mps2: 2.0
  max_yaw_rate_degps: 120
  max_tilt_deg: 20
  max_step_m: 0.03
  min_turn_radius_m: 0.8
