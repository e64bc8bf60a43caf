#include "planning/view_model.hpp"

#include <utility>

#include "services/segment_geometry.hpp"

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
  const auto [on_a, on_b] = services::closestPointsOfSegments(a0, a1, b0, b1);
  return (on_a - on_b).norm();
}

}  // namespace dronebee::planning
