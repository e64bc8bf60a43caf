#include "sim/ground_contact.hpp"

#include <algorithm>

namespace dronebee::sim {

Wrench groundWrench(const description::GroundContactParams& params, const BodyState& s) {
  Wrench out;
  const Eigen::Matrix3d r = s.orientation.toRotationMatrix();
  for (const Eigen::Vector3d& foot : params.feet) {
    const Eigen::Vector3d p = s.position + r * foot;
    if (p.z() >= 0.0) continue;
    const Eigen::Vector3d v = s.velocity + r * s.angular_velocity.cross(foot);
    const double normal = std::max(0.0, -params.stiffness * p.z() - params.damping * v.z());
    Eigen::Vector2d tangential = -params.friction_damping * v.head<2>();
    const double limit = params.friction * normal;
    if (tangential.norm() > limit) tangential *= limit / tangential.norm();
    const Eigen::Vector3d f_body = r.transpose() * Eigen::Vector3d(tangential.x(), tangential.y(), normal);
    out.force += f_body;
    out.torque += foot.cross(f_body);
  }
  return out;
}

bool onGround(const description::GroundContactParams& params, const BodyState& s) {
  const Eigen::Matrix3d r = s.orientation.toRotationMatrix();
  for (const Eigen::Vector3d& foot : params.feet) {
    if ((s.position + r * foot).z() < 1e-3) return true;
  }
  return false;
}

}  // namespace dronebee::sim
