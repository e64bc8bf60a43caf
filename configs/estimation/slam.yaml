# Stereo visual SLAM: front end and stereo matching (estimation/slam/slam_params.hpp), for the
# 432x240 stereo cameras of configs/sensors/default.yaml. Pixel sizes are level-0 pixels.
pyramid:
  levels: 4          # level 0 = the image
  scale: 1.2         # size ratio between levels
fast:
  threshold: 20      # grey levels
  arc_min: 9         # bounded rectification: the longest bright/dark arc of the 16-pixel circle
  arc_max: 14        # must be in [arc_min, arc_max]; longer arcs are edges and blobs
culling:
  tile_size: 12      # level-0 px per tile side; one corner per tile survives
  max_features: 1000 # per image, the strongest
stereo:
  row_band: 2.0      # rows either side (scaled by the feature's level)
  min_disparity: 0.0
  max_disparity: 96.0  # px: 0.27 m at f 258 px, B 0.10 m
  max_hamming: 80    # of 256 bits
  ratio: 0.9         # best / second-best Hamming distance
  sad_half_window: 5 # SAD window 11x11 at the feature's level
  sad_search: 4      # px either side of the descriptor match
  mad_k: 3.0         # outlier: SAD cost above median + mad_k * 1.4826 MAD
tracking:            # frame-to-local-map tracking (estimation/slam/tracking.hpp)
  search_radius: 15.0  # px around the predicted projection (x the scale of the level)
  refine_radius: 4.0   # px, second search around the optimised projection
  max_hamming: 70      # of 256 bits
  ratio: 0.9           # best / second-best Hamming distance
  min_inliers: 20      # fewer after the pose optimisation: not tracked
  pixel_sigma: 1.0     # px at level 0, for the residuals and the covariance
  local_keyframes: 10  # the reference keyframe's most covisible, for the local map
  recently_lost_s: 1.0 # untracked this long: lost, the map starts again
  kf_ratio: 0.8        # new keyframe: inliers < kf_ratio x the reference keyframe's points,
  kf_min_inliers: 60   #   or < kf_min_inliers,
  kf_max_interval_s: 1.0  # or this long after the last one
  max_depth_baselines: 80.0  # stereo points farther than this many baselines (8 m here) are not made
mapping:             # local mapping on each new keyframe (estimation/slam/local_mapping.hpp)
  ba_window: 12        # covisible keyframes optimised (the others that see their points: fixed)
  ba_iterations: 10
  min_found_ratio: 0.25  # points found in fewer of the frames they were visible in: culled
  redundant_ratio: 0.9   # keyframes whose points are this much seen by
  redundant_observers: 3 #   this many other keyframes: culled
  triangulation_neighbours: 0  # points also triangulated with this many covisible keyframes (0: stereo
                               # only; 5 made the ATE worse, docs/slam)
