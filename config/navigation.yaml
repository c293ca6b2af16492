# The navigation stack's knobs (DESIGN.md §3-4), the same on the robot and in simulation.
# What belongs to a robot — its footprint, clearance, tilt and step limits, settling mode —
# comes from config/robots/; this file holds how the layers see.

short_range:                 # the instantaneous layer: the latest scan, in the robot frame
  resolution_m: 0.1
  radius_m: 10.0             # a square grid of 2 * radius / resolution cells a side
  ring: 10                   # instantaneous costmaps kept (a second of scans at 10 Hz)
  max_roughness_m: 0.04      # RMS about the settled plane beyond which ground is lethal
  max_body_points: 2         # points tolerated inside the settled body (noise, dust)
  min_support_points: 3      # ground points under each quarter of the footprint
  surround_m: 0.5            # ground seen this close around an empty footprint: a hole

ground_segmentation:         # line fit in polar segments (nav/ground_segmentation.hpp)
  segments: 180
  bin_m: 0.8
  max_range_m: 40.0
  max_slope: 0.15            # rise over run of a ground line
  max_fit_error_m: 0.06
  max_jump_m: 0.05
  below_ground_m: 0.15       # ground this far below the line is still ground
