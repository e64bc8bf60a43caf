#include "sim/mass_properties.hpp"

namespace dronebee::sim {

Eigen::Matrix3d parallelAxis(const Eigen::Matrix3d& inertia_com, double mass, const Eigen::Vector3d& offset) {
  return inertia_com + mass * (offset.squaredNorm() * Eigen::Matrix3d::Identity() - offset * offset.transpose());
}

description::RigidPart solidSphere(double mass, double radius, const Eigen::Vector3d& center) {
  description::RigidPart p;
  p.name = "sphere";
  p.mass = mass;
  p.com = center;
  p.inertia = Eigen::Matrix3d::Identity() * (0.4 * mass * radius * radius);
  return p;
}

MassProperties combine(const std::vector<description::RigidPart>& parts) {
  MassProperties out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const description::RigidPart& p : parts) {
    out.mass += p.mass;
    moment += p.mass * p.com;
    out.inertia_origin += parallelAxis(p.inertia, p.mass, p.com);
  }
  if (out.mass > 0) out.com = moment / out.mass;
  return out;
}

}  // namespace dronebee::sim
