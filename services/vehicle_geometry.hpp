#pragma once
// Where the jaw is: the off-centre gripper sits at the end of an arm along the body x (roll) axis.
// Visual servoing aligns the jaw centre, not the airframe, with the apple.
#include <Eigen/Geometry>

namespace dronebee::services {

struct VehicleGeometry {
  Eigen::Vector3d jaw_center_body = Eigen::Vector3d(0.84, 0.0, -0.05);  // m, body FLU
  Eigen::Vector3d camera_body = Eigen::Vector3d(0.20, 0.0, 0.05);       // m, RGB-D camera, body
  // The jaw's fingertip circle shrinks linearly with the actuator stroke (sim/gripper.hpp).
  double jaw_open_radius = 0.09;     // m, at stroke 0
  double jaw_closed_radius = 0.012;  // m, at jaw_stroke_max
  double jaw_stroke_max = 0.10;      // m

  /// The stroke whose fingertip circle has `radius` (clamped to the stroke range).
  double strokeForJawRadius(double radius) const {
    const double span = jaw_open_radius - jaw_closed_radius;
    if (!(span > 0.0)) return 0.0;
    const double s = (jaw_open_radius - radius) / span * jaw_stroke_max;
    return s < 0.0 ? 0.0 : (s > jaw_stroke_max ? jaw_stroke_max : s);
  }

  Eigen::Vector3d jawInWorld(const Eigen::Vector3d& position, const Eigen::Quaterniond& q) const {
    return position + q * jaw_center_body;
  }
  /// Airframe position that puts the jaw at `jaw_world` with heading `yaw` (level flight).
  Eigen::Vector3d airframeForJaw(const Eigen::Vector3d& jaw_world, double yaw) const {
    return jaw_world - Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * jaw_center_body;
  }
};

}  // namespace dronebee::services
