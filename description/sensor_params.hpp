#pragma once
// Parameters of the simulated sensors (configs/sensors/*.yaml): IMU, the SLAM-like pose sensor,
// the stereo rig, the RGB-D camera and the gripper feedback. Camera extrinsics are body (FLU) ->
// camera optical frame (x right, y down, z forward).
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "config/bounds.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::description {

struct ImuParams {
  double rate_hz = 400.0;
  double gyro_noise_density = 8.7e-5;   // rad/s/sqrt(Hz)
  double gyro_random_walk = 4.0e-5;     // rad/s^2/sqrt(Hz)
  double gyro_turn_on_bias = 0.005;     // rad/s, 1-sigma per axis, drawn at start
  double accel_noise_density = 3.9e-3;  // m/s^2/sqrt(Hz)
  double accel_random_walk = 6.0e-4;    // m/s^3/sqrt(Hz)
  double accel_turn_on_bias = 0.05;     // m/s^2, 1-sigma per axis
  double vibration_accel = 0.8;         // m/s^2 amplitude per rotor at max speed (1x imbalance)
  double vibration_gyro = 0.01;         // rad/s amplitude per rotor at max speed
  double accel_range = 16 * 9.80665;    // m/s^2, saturation
  double gyro_range = 34.9;             // rad/s (2000 deg/s)
};

/// Stands in for stereo visual SLAM until it exists: body pose at a camera rate, late, noisy,
/// sometimes missing. It is a pose sensor, not SLAM: it never sees the images.
struct PoseSensorParams {
  double rate_hz = 30.0;
  double latency_min = 0.030;        // s
  double latency_max = 0.080;        // s
  double position_noise = 0.01;      // m, 1-sigma per axis
  double attitude_noise = 0.0087;    // rad, 1-sigma per axis (0.5 deg)
  double drift_random_walk = 0.002;  // m/sqrt(s), slow world-frame position drift (0 = none)
  double dropout_rate = 0.05;        // 1/s, mean rate at which an outage begins
  double dropout_min = 0.2;          // s
  double dropout_max = 1.0;          // s
};

struct CameraParams {
  services::CameraIntrinsics intrinsics;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();                  // m, body
  Eigen::Quaterniond body_to_camera = Eigen::Quaterniond::Identity();  // rotates body vectors into camera
  double read_noise = 1.5;                                             // DN RMS, additive pixel noise
};

struct StereoParams {
  /// skew's range, for the sensors YAML and `sim record --skew` alike.
  static constexpr config::Bound kSkewBound = config::Bound::closed(-1.0, 1.0);
  bool enabled = true;
  bool draw_vehicle = false;  // draw the own arm and jaw (in view by geometry; off: SLAM masks it)
  double rate_hz = 30.0;
  double skew = 0.0;  // s, cam1 captures this long after cam0 (unsynchronised rig)
  CameraParams cam0;  // left
  CameraParams cam1;  // right
};

struct DepthNoiseParams {
  double coeff = 0.03;             // 1/m: sigma_z = coeff * z^2 (3 cm at 1 m)
  double min_depth = 0.28;         // m, closer is invalid
  double max_depth = 4.0;          // m, farther is invalid
  double edge_threshold = 0.05;    // m, neighbour depth jump that marks an edge
  double edge_invalid_prob = 0.5;  // edge pixel dropped
  double edge_flying_prob = 0.3;   // edge pixel takes a mix of the two sides ("flying pixel")
  double dropout_prob = 0.005;     // random invalid pixels elsewhere
};

struct RgbdParams {
  bool enabled = true;
  bool draw_vehicle = true;  // draw the own arm and jaw, which this camera looks along
  double rate_hz = 30.0;
  CameraParams color;  // depth is registered to this camera
  DepthNoiseParams depth;
};

struct SensorParams {
  std::string source;
  ImuParams imu;
  PoseSensorParams pose;
  StereoParams stereo;
  RgbdParams rgbd;
};

}  // namespace dronebee::description
