#include "planning/view_model.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::planning {

Eigen::Quaterniond forwardLookingCamera(double pitch_down) {
  // Optical axes in body FLU: z (forward) = +x, x (right) = -y, y (down) = -z; then the pitch.
  Eigen::Matrix3d camera_to_body;
  camera_to_body.col(0) = -Eigen::Vector3d::UnitY();
  camera_to_body.col(1) = -Eigen::Vector3d::UnitZ();
  camera_to_body.col(2) = Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d pitch = Eigen::AngleAxisd(pitch_down, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return Eigen::Quaterniond((pitch * camera_to_body).transpose());
}

ViewModel::ViewModel(ViewModelParams params) : p_(std::move(params)) {}

bool ViewModel::sees(const services::Pose& vehicle, const Eigen::Vector3d& point) const {
  const Eigen::Vector3d camera = vehicle.position + vehicle.orientation * p_.camera_body;
  const Eigen::Vector3d in_body = vehicle.orientation.conjugate() * (point - camera);
  const Eigen::Vector3d c = p_.body_to_camera * in_body;
  if (c.z() < p_.min_range || c.z() > p_.max_range) return false;
  const services::CameraIntrinsics& k = p_.intrinsics;
  const double u = k.fx * c.x() / c.z() + k.cx, v = k.fy * c.y() / c.z() + k.cy;
  if (u < p_.margin_px || v < p_.margin_px || u > k.width - 1 - p_.margin_px || v > k.height - 1 - p_.margin_px)
    return false;
  // Line of sight from the camera to the point, in body coordinates, against the arm.
  const Eigen::Vector3d target = p_.camera_body + in_body;
  if (segmentDistance(p_.camera_body, target, p_.arm_root, p_.arm_tip) <= p_.tube_radius) return false;
  return segmentDistance(p_.camera_body, target, p_.arm_tip, p_.arm_tip) > p_.jaw_radius;
}

double segmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                       const Eigen::Vector3d& b1) {
  // Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
  const Eigen::Vector3d d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-12 && e <= 1e-12) return r.norm();
  if (a <= 1e-12) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-12) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-12 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((a0 + d1 * s) - (b0 + d2 * t)).norm();
}

}  // namespace dronebee::planning
