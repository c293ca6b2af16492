# The built-in fault set (`talus sim --faults default`): one of each fault the simulator
# injects, spread over a mission so that each has settled before the next (a 600 s mission
# on the mine). What each does: platform/sim/fault_script.hpp. The drive faults act on the
# robot's first CAN drive and the bus faults on the drives' bus; the legged Spot has neither,
# and its summary counts them as not applicable, as it does the one-of-two-lidars fault on a
# robot with one lidar. The obstacle is a 2 m wall, narrower than the mine's tunnels: an
# obstacle that appears after the plans were made, to be gone round (a dead end for good
# would end the mission; it has its own test).
faults:
  - {at_s: 30, fault: odometry_jump, source: lio, m: 1.0}
  - {at_s: 70, fault: odometry_drift, source: lio, mps: 0.3, for_s: 10}
  - {at_s: 110, fault: odometry_stop, source: lio, for_s: 10}
  - {at_s: 150, fault: lidars_silent, for_s: 2}
  - {at_s: 190, fault: dust, radius_m: 15, density: 0.3, for_s: 15}
  - {at_s: 240, fault: heartbeat_lost, for_s: 1}
  - {at_s: 280, fault: drive_fault}
  - {at_s: 320, fault: bus_off, for_s: 0.5}
  - {at_s: 340, fault: can_drop, fraction: 0.1, for_s: 10}
  - {at_s: 360, fault: odometry_stop, source: vio, for_s: 20}
  - {at_s: 400, fault: mud, radius_m: 3, slip: 0.6, sink_mps: 0.05}
  - {at_s: 440, fault: lidar_silent, for_s: 10}
  - {at_s: 470, fault: task_overrun, task: local_planner, us: 30000, for_s: 20}
  - {at_s: 510, fault: obstacle, ahead_m: 5, width_m: 2, height_m: 2}
