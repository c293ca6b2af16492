# The simulated platform's sensors and physics (DESIGN.md §2 platform/sim). The world and
# robot are chosen on the command line; `--seed` overrides `seed` and the world's seed.
seed: 1
physics_hz: 200
threads: 2                 # the simulated lidars' ray casts run on this many threads
run_ahead: true            # under virtual time the platform advances to the next tick on a
                           # thread of its own while the sensing tasks run (the drive's group
                           # runs first: config/schedule.yaml). Neither changes the results.

lidar:                     # every lidar of the robot (its YAML names their models)
  rotation_hz: 10
  max_range_m: 100
  range_noise_m: 0.01      # standard deviation
  dropout: 0.002           # probability a return is lost
  dust_max_range_m: 8      # dust echoes appear within this range

wheel_odometry:            # integrates the wheels: blind to slip
  rate_hz: 50
  scale_error: 0.02        # wheel radius error
  yaw_rate_bias_degps: 0.3

imu:
  rate_hz: 100
  gyro_noise_degps: 0.05
  attitude_noise_deg: 0.2

lio:                        # an external lidar-inertial estimator
  rate_hz: 10
  noise_m: 0.02            # standard deviation of its error, which wanders (Gauss-Markov)
  noise_time_s: 2.0        # ... with this correlation time: a real estimator drifts, it does
                           # not jitter from pose to pose (0: white noise)
  dust_noise_m: 0.5        # in dust zones
  dust_dropout: 0.5        # probability a pose is not delivered in dust
  dropout: 0.0             # probability a pose is not delivered anywhere
  jump_every_s: 0          # a relocalisation jump this often (0: never) ...
  jump_m: 0.0              # ... of this size, in a direction from the seeded generator

vio:                        # an external visual-inertial estimator, in a frame of its own
  rate_hz: 20
  scale_error: 0.01        # standard deviation of its error in distance ...
  yaw_rate_bias_degps: 0.1 # ... and in turn rate, each wandering (Gauss-Markov)
  drift_time_s: 30         # ... with this correlation time
  dust_dropout: 0.8        # probability a pose is not delivered in dust (the rest degraded)

recorder:
  ring_bytes: 8388608
  segment_bytes: 268435456
  max_segments: 8

health:
  warn_after: 1
  recovery_after: 2
  safe_stop_after: 3
  fatal_after: 5
