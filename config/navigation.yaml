# The navigation stack's knobs (DESIGN.md §3-4), the same on the robot and in simulation.
# What belongs to a robot — its footprint, clearance, tilt and step limits, settling mode —
# comes from config/robots/; this file holds how the layers see.

short_range:                 # the instantaneous layer: the latest scan, in the robot frame
  resolution_m: 0.1
  radius_m: 10.0             # a square grid of 2 * radius / resolution cells a side
  ring: 10                   # instantaneous costmaps kept (a second of scans at 10 Hz)
  max_roughness_m: 0.04      # RMS about the settled plane beyond which ground is lethal
  max_body_points: 2         # points tolerated inside the settled body (noise, dust)
  min_support_points: 3      # ground points under each part of the footprint:
  support_parts: 2           # its length cut into this many, its width halved
  surround_m: 0.5            # ground seen this close around an empty footprint: a hole

mid_range:                   # the last scans registered with odometry, settled coarsely
  resolution_m: 0.3
  radius_m: 50.0
  scans: 10                  # the window (a second of scans at 10 Hz)
  noise_floor_m: 0.3         # clearance raised to this: smaller rocks are the short range's
  max_roughness_m: 0.1
  max_body_points: 4
  min_support_points: 6
  support_parts: 2
  surround_m: 0.9

long_range:                  # occupancy belief (log-odds, OctoMap's probabilities), walls only
  resolution_m: 1.0
  radius_m: 128.0            # the volume's half side
  height_m: 32.0             # the volume's height, centred on the robot
  max_range_m: 100.0         # returns beyond clear their ray this far
  wall_height_m: 3.0         # occupied voxels stacked this high make a wall
  merge_after_voxels: 2      # walk a ray back until it has run this far through cleared voxels; 0: every ray whole

ground_segmentation:         # line fit in polar segments (nav/ground_segmentation.hpp)
  segments: 180
  bin_m: 0.8
  max_range_m: 40.0
  max_slope: 0.30            # rise over run of a ground line: the mine's 10-12° ramps (the
                             # library default, 0.15, suits KITTI's streets and calls them obstacles)
  max_fit_error_m: 0.06
  max_jump_m: 0.05
  below_ground_m: 0.15       # ground this far below the line is still ground

local_planner:               # motion primitives scored on the short range (nav/local_planner.hpp)
  speeds: 4                  # forward speeds, evenly up to the robot's top speed
  curvatures: 31             # of each first motion; never tighter than the robot turns
  continuations: 11          # after each first motion
  turn_rates: 2              # turns on the spot each way, where the robot can
  lateral_speeds: 2          # sideways speeds each way, legged robots only
  first_s: 1.0               # the first motion; the continuation fills the horizon
  reach_s: 0.5               # the dynamic window: first motions within what the platform turns
                             # and slows from its measured twist in this time, at its accelerations
  min_horizon_s: 2.0         # the horizon grows with speed between these
  max_horizon_s: 4.0
  reach_fraction: 0.8        # no primitive reaches beyond this share of the short range
  reverse_speed_fraction: 0.3   # of the top speed (wheels and tracks; 0: never back up)
  lateral_speed_fraction: 0.5   # of the top speed (legged)
  unknown_cost: 100          # the risk posture: what an unseen cell costs (254: never enter one) ...
  blind_margin_m: 0.3        # ... where the mid range saw ground, and within this beyond the
                             # lidars' blind radius of the start (the robot's height over its lowest
                             # beam: 2.05 m for the Husky); unseen by both, lethal: a drop, a hole
  unknown_near_lethal_m: 0.5 # ... and lethal this close to a lethal cell (the near side of a wall)
  rim_margin_m: 0.6          # no closer than this to unseen ground the lidar should have seen:
                             # a footprint just over a drop still has ground under every part
  cost_weight: 0.3           # the score's terms, in m/s of progress: the worst traversable cost
  clearance_m: 0.5           #   closer than this to a lethal cell ...
  clearance_weight: 0.5      #   ... costs up to this
  smoothness_weight: 0.1     #   per rad/s of yaw rate away from the current command
  reverse_weight: 0.4        #   backing up
  safe_weight: 0.2           #   all continuations safe, against none
  waypoint_tolerance_m: 0.75 # a waypoint is reached this close

mid_range_planner:           # the cost to go on the mid-range grid (nav/cost_to_go.hpp)
  cost_weight: 2.0           # a cell of the worst traversable cost costs 1 + this per metre
  unknown_factor: 1.5        # an unseen cell's cost per metre
  free_radius_m: 1.0         # never lethal this close to the robot
  trusted_m: 10.0            # farther, what the mid range calls lethal costs the most (its grazing
                             # views of holes, crests and slopes mislead it) unless the long range sees a wall
  slip_factor: 6.0           # where the wheels slipped (mud: no layer sees it), per metre
  slip_mark_m: 2.5           # ... marked this far round the robot

tracking:                    # following the chosen primitive (nav/primitive_tracker.hpp)
  k_along: 1.0
  k_cross: 2.0
  k_yaw: 2.0
  k_turn: 1.0
  k_cross_lateral: 1.0
  max_age_s: 0.6             # an older plan is not followed: stop

odometry:                    # the odometry multiplexer (nav/odometry_mux.hpp)
  preference: [lio, vio, wheel_inertial]  # followed: the first of these that is clean
  timeout_s: 0.5             # a source silent this long is out
  max_position_sigma_m: 0.3  # ... one reporting more uncertainty than this
  limit_factor: 2.0          # ... one moving, turning or accelerating faster than the robot's
  speed_noise_mps: 0.5       #   limits times this plus these margins for the sources' noise
  yaw_rate_noise_degps: 30
  acceleration_noise_mps2: 5.0
  consistency_window_s: 1.5  # the sources' motions over this window are compared:
  consistency_m: 0.15        #   they agree within this plus
  consistency_ratio: 0.1     #   this share of the distance, and
  consistency_yaw_deg: 6     #   turn alike within this
  slip_ratio: 0.5            # the wheels going this much further than the robot: slip
  recover_s: 2.0             # clean this long before a source is followed again
  glide_mps: 0.05            # the pose glides back onto the first-preferred source's frame
  glide_degps: 0.5           # ... (its map: the goals') at most this fast once it is followed again

recovery:                    # the health monitor's policy (nav/health_monitor.hpp)
  nothing_safe_s: 1.5        # trouble: nothing safe this long ...
  no_route_s: 3.0            # ... no way from the robot's place this long ...
  progress_window_s: 3.0     # ... or over this window, told to move at least
  min_commanded_m: 0.3       #   this far (0.1 m/s, as the simulator's judge: 0.5 m in 5 s), the robot moved less than
  progress_fraction: 0.25    #   this share of it (the simulator calls 10 % over 5 s stuck) ...
  headway_window_s: 30.0     # ... or over this window it drove at least
  headway_min_m: 10.0        #   this far and ended up less than
  headway_fraction: 0.2      #   this share of it from where it began: circling ...
  headway_least_m: 1.0       #   or less than this however little it drove: standing still
  reset_after_m: 5.0         # this far from the last trouble's place, in nominal driving, resets the ladders
  trail_spacing_m: 0.25      # the trail the robot came by: a pose this far apart ...
  trail_poses: 400           # ... this many (100 m)
  clear_rebuild_s: 1.0       # clear maps: held still this long while fresh scans come in
  backtrack_m: 2.0           # backtrack: this far back along the trail ...
  arrive_m: 0.3              # ... to within this
  clearance_drive_m: 2.0     # max clearance: this far along the clearest bearing ...
  clearance_sector_deg: 20   # ... a bearing as clear as its sector of ± this
  wall_follow_m: 4.0         # wall follow: this far along the nearest wall ...
  wall_distance_m: 0.5       # ... this far from it (lethal cells count the footprint already)
  time_limit_s: {clear_maps: 5, backtrack: 15, max_clearance: 10, wall_follow: 20}
  blind_s: 10.0              # no costmap this long (every lidar silent): safe stop
  drives_down_s: 10.0        # a drive out of operation this long: safe stop
  odometry_lost_s: 10.0      # no odometry source clean this long: safe stop
  tip_margin_deg: 5          # trouble: leaning within this of the robot's max_tilt_deg
  ladder:                    # per trouble, the behaviours in turn; spent, the robot stops safely
    nothing_safe:            # no clear_maps: forgetting what was seen where the lidars are blind
                             # holds a robot that memory lets move (the X-Maxx on rough)
      - {recovery: backtrack, tries: 2}
      - {recovery: max_clearance, tries: 1}
      - {recovery: wall_follow, tries: 1}
    no_progress:
      - {recovery: backtrack, tries: 2}
      - {recovery: max_clearance, tries: 1}
      - {recovery: wall_follow, tries: 1}
    no_route:
      - {recovery: clear_maps, tries: 1}
      - {recovery: wall_follow, tries: 2}
    tip_over:                # back down the way it came; twice there, and it stops before it tips
      - {recovery: backtrack, tries: 2}
