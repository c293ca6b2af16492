# The navigation executive's task table (DESIGN.md §1): the whole schedule at a glance.
#
# Rate groups are threads; the fastest gets SCHED_FIFO fifo_priority_max, each slower one a
# step less (rate-monotonic; of equal periods the one listed first ranks higher, and under
# virtual time runs first in each tick). Periods must be harmonic. A task runs in every `divisor`-th
# instance of its group, starting at instance `offset`; within an instance tasks run in
# ascending `order` and may hand data straight down that chain. `budget_us` is the task's
# execution-time budget: the budgets of the tasks sharing an instance must fit the group's
# period, and a task that exceeds its budget counts an overrun.
fifo_priority_max: 80

rate_groups:
  - name: control          # 100 Hz: drive commands and the CAN drives. First: it preempts
    period_us: 10000       # sensing, and under virtual time the simulator can run ahead
    cpu: 1                 # once it has run
  - name: sensing          # 50 Hz: drain the lidar and odometry ports, then (at 10 Hz) see;
                           # the layers' heavy tasks take turns in different instances
    period_us: 20000
    cpu: 1
  - name: slow             # 10 Hz: health and watchdog
    period_us: 100000
    cpu: 0

tasks:
  - name: odometry_ingest  # decodes odometry datagrams; its poses de-skew the scans
    group: sensing
    budget_us: 1000
    order: 0
  - name: lidar_ingest     # lidar packets -> decoder -> de-skewed scans
    group: sensing
    budget_us: 3000
    order: 1
  - name: short_range      # the latest scans -> ground segmentation -> settling -> costmap
    group: sensing
    divisor: 5             # 10 Hz, the scans' rate
    offset: 2
    budget_us: 14000
    order: 2
  - name: mid_range_scans  # each labelled scan and its pose into the mid-range window
    group: sensing
    divisor: 5
    offset: 2
    budget_us: 1000
    order: 3
  - name: long_range       # each scan into the occupancy volume; the wall grid
    group: sensing
    divisor: 5
    offset: 3
    budget_us: 8000        # tunnels: near walls make many rays; a 1 m climb re-projects every column
    order: 4
  - name: local_planner    # the primitives scored on the newest costmap; the plan to track. In
    group: sensing         # long_range's instance: short_range's has no room left
    divisor: 5
    offset: 3
    budget_us: 2000        # 1.0-1.2 ms (bench_planning, and in the mine)
    order: 5
  - name: health_monitor   # judges each plan: trouble, recovery, safe stop (nav/health_monitor.hpp)
    group: sensing
    divisor: 5
    offset: 3
    budget_us: 3000        # some 4 us a plan; clearing the maps, once a recovery, some 2.5 ms
    order: 6
  - name: mid_range        # the window settled coarsely into the 50 m grid, at 2 Hz
    group: sensing
    divisor: 25
    offset: 4
    budget_us: 16000       # the VLP-16 mine: 14 ms median, 20 ms at the 99th percentile
    order: 7
  - name: mid_range_planner  # the cost to go toward the route's waypoint, at 2 Hz, in an
    group: sensing           # instance of its own (mid_range fills its)
    divisor: 25
    offset: 9
    budget_us: 8000
    order: 8
  - name: drive            # the body velocity to drive at (50 Hz): the plan tracked
    group: control
    divisor: 2
    budget_us: 1000
    order: 0
  - name: can_control      # CiA 402 master: feedback in, kinematics, RPDOs and SYNC out
    group: control
    budget_us: 1000
    order: 1
  - name: health
    group: slow
    budget_us: 1000
    order: 0
