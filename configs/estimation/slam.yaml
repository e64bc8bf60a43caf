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
