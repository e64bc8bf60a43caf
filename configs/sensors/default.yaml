# Simulated sensors of Drone-Bee. Camera mounts are given in the body frame (FLU, origin at the
# rotor centroid); a camera with yaw 0 and pitch_down 0 looks along body +x. The optical frame is
# x right, y down, z forward (OpenCV). [paper] = Kumar & Behera, RA-L 2024.

imu:                              # DJI FC / InvenSense MPU-6000-class MEMS IMU
  rate_hz: 400                    # [DJI OSDK high-rate IMU topic]
  gyro_noise_density: 8.7e-5      # rad/s/sqrt(Hz) [datasheet MPU-6000: 0.005 deg/s/sqrt(Hz)]
  gyro_random_walk: 4.0e-5        # rad/s^2/sqrt(Hz) [assumption: Kalibr-style figure for MPU-class parts]
  gyro_turn_on_bias: 0.005        # rad/s 1-sigma [assumption: residual after the FC's gyro calibration]
  accel_noise_density: 3.9e-3     # m/s^2/sqrt(Hz) [datasheet MPU-6000: 400 ug/sqrt(Hz)]
  accel_random_walk: 6.0e-4       # m/s^3/sqrt(Hz) [assumption]
  accel_turn_on_bias: 0.05        # m/s^2 1-sigma [assumption: residual after calibration; datasheet +-50 mg raw]
  vibration_accel: 0.8            # m/s^2 per rotor at max speed, once per revolution [assumption: soft-mounted FC]
  vibration_gyro: 0.01            # rad/s per rotor at max speed [assumption]
  accel_range_g: 16               # [datasheet MPU-6000 full scale]
  gyro_range_dps: 2000            # [datasheet MPU-6000 full scale]

pose_sensor:                      # SLAM-like pose sensor (stand-in for stereo VSLAM; sees no images)
  rate_hz: 30                     # [stereo camera rate]
  latency_min: 0.030              # s [assumption: 30-80 ms, typical ORB-SLAM tracking time on a Jetson]
  latency_max: 0.080              # s
  position_noise: 0.01            # m 1-sigma per axis [assumption: centimetre noise]
  attitude_noise_deg: 0.5         # [assumption]
  drift_random_walk: 0.002        # m/sqrt(s) [assumption: slow VO drift between loop closures]
  dropout_rate: 0.05              # 1/s [assumption: tracking lost now and then]
  dropout_min: 0.2                # s
  dropout_max: 1.0                # s

stereo:                           # two global-shutter grey cameras
  enabled: true                   # false: RGB-D only (e.g. missions flown on the SLAM-like pose sensor)
  draw_vehicle: false             # the arm is in view of these too (8-25 deg below the axis); off so
                                  # that SLAM work sees the scene alone [assumption: a real rig masks it]
  rate_hz: 30                     # [paper]
  skew: 0.0                       # s, cam1 after cam0 (unsynchronised rig: e.g. 0.005)
  read_noise: 1.5                 # DN RMS [assumption]
  cam0:                           # left
    width: 432                    # [paper]
    height: 240
    intrinsics: [258.0, 258.0, 215.5, 119.5]   # fx fy cx cy [assumption: ~80 deg HFOV lens]
    distortion: [-0.12, 0.02, 0.0, 0.0, 0.0]   # k1 k2 p1 p2 k3 (plumb_bob) [assumption: mild barrel]
    position: [0.12, 0.05, 0.06]  # m, body [assumption: baseline 0.10 m, above the arm root]
    yaw_deg: 0.0
    pitch_down_deg: 0.0
  cam1:                           # right
    width: 432
    height: 240
    intrinsics: [258.0, 258.0, 215.5, 119.5]
    distortion: [-0.12, 0.02, 0.0, 0.0, 0.0]
    position: [0.12, -0.05, 0.06]
    yaw_deg: 0.0
    pitch_down_deg: 0.0

rgbd:                             # Intel RealSense D435i, colour stream with aligned depth
  enabled: true
  draw_vehicle: true              # the own arm tube, jaw hub and fingers, which this camera looks along
  rate_hz: 30                     # [datasheet D435i: 30 fps]
  read_noise: 2.0                 # DN RMS [assumption]
  color:
    width: 320                    # [D435i colour supports 320x240]
    height: 240
    intrinsics: [307.5, 307.5, 159.5, 119.5]   # [derived: D435i colour 640x480 fx ~615, halved]
    distortion: [0.0, 0.0, 0.0, 0.0, 0.0]      # [datasheet: RealSense colour intrinsics ~zero distortion]
    position: [0.20, 0.0, -0.02]  # m, body [assumption: under the arm root, looking along the arm]
    yaw_deg: 0.0
    pitch_down_deg: 5.0
  depth:
    # sigma_z = coeff * z^2. [paper: ~3 cm RMS at the harvesting distance, taken as 1.0 m]. The
    # D435 datasheet's ideal-target formula z^2 * subpixel / (f * B) gives ~0.4 cm at 1 m; real
    # low-texture fruit and leaves measure far worse, which is what the stack has to cope with.
    coeff: 0.03                   # 1/m
    min_depth: 0.28               # m [datasheet D435: min-Z ~0.28 m at 848x480]
    max_depth: 4.0                # m [assumption: beyond this the stream is too noisy to use]
    edge_threshold: 0.05          # m [assumption]
    edge_invalid_prob: 0.5        # [assumption: stereo matching fails at occlusion boundaries]
    edge_flying_prob: 0.3         # [assumption: "flying pixels" between foreground and background]
    dropout_prob: 0.005           # [assumption]
