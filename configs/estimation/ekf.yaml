# Error-state EKF (IMU + 6-DoF pose). Noise densities in the Kalibr convention. The defaults here
# match the simulator's MPU-class IMU (configs/sensors/default.yaml) inflated by about 2x for
# rotor vibration, which the filter does not model.
imu:
  accel_noise_density: 8.0e-3   # m/s^2/sqrt(Hz)
  gyro_noise_density: 2.0e-4    # rad/s/sqrt(Hz)
  accel_random_walk: 1.0e-3     # m/s^3/sqrt(Hz)
  gyro_random_walk: 5.0e-5      # rad/s^2/sqrt(Hz)
  imu_to_body_rpy_deg: [0.0, 0.0, 0.0]
gravity: 9.81

initial:
  position_sigma: 0.05
  velocity_sigma: 0.5
  attitude_sigma: 0.05
  accel_bias_sigma: 0.2
  gyro_bias_sigma: 0.05

history: 0.5               # s kept for late poses (the pose sensor is 30-80 ms late)
gate_chi2: 22.46           # chi-square, 6 DoF, p = 0.999
divergence_rejections: 15  # 0.5 s of gated-out poses at 30 Hz
max_position_sigma: 2.0
stale_pose: 0.5
max_imu_gap: 0.05
reinitialize_when_diverged: true
