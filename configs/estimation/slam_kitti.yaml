# The stereo SLAM on KITTI's car rig (1226x370, fx 707, baseline 0.54 m): configs/estimation/slam.yaml's
# values (for the drone's 432x240 rig) but for these. Missing keys keep the defaults of
# estimation/slam/slam_params.hpp. `dronebee slam run --format kitti` reads this file unless --params.
tracking:
  max_depth_baselines: 40.0  # 21 m: points beyond have under 18 px of disparity and poor depth
                             # (ATE on the KITTI clip 9.6 cm at 40, 15.6 cm at 80)
