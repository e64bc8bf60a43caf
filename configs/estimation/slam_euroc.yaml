# The stereo SLAM on the real EuRoC VI-sensor (752x480, fx 458, baseline 0.11 m): configs/estimation/slam.yaml's
# values (tuned on the simulator's clean 432x240 images) but for these. Missing keys keep the defaults of
# estimation/slam/slam_params.hpp. Use with `dronebee slam run --params configs/estimation/slam_euroc.yaml`.
tracking:
  max_depth_baselines: 40.0  # 4.4 m: real images give farther points too noisy a depth
                             # (static drift on the micro clip: 4.4 mm at 40, 12 mm at 80)
