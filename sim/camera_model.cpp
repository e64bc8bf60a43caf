#include "sim/camera_model.hpp"

namespace dronebee::sim {

CameraPose cameraPose(const services::Pose& body, const description::CameraParams& mount) {
  CameraPose c;
  const Eigen::Matrix3d r_wb = body.orientation.toRotationMatrix();
  c.rotation = r_wb * mount.body_to_camera.conjugate().toRotationMatrix();
  c.position = body.position + r_wb * mount.position;
  return c;
}

Eigen::Vector2d distortNormalised(const services::CameraIntrinsics& k, const Eigen::Vector2d& xy) {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k.k1 + r2 * (k.k2 + r2 * k.k3));
  return Eigen::Vector2d(x * radial + 2 * k.p1 * x * y + k.p2 * (r2 + 2 * x * x),
                         y * radial + k.p1 * (r2 + 2 * y * y) + 2 * k.p2 * x * y);
}

Eigen::Vector2d projectPoint(const services::CameraIntrinsics& k, const Eigen::Vector3d& p_cam) {
  const Eigen::Vector2d d = distortNormalised(k, p_cam.head<2>() / p_cam.z());
  return Eigen::Vector2d(k.fx * d.x() + k.cx, k.fy * d.y() + k.cy);
}

}  // namespace dronebee::sim
