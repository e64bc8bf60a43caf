#include "leaf_support/jaw_alignment.hpp"

#include <cmath>

namespace dronebee::leaf_support {

JawAlignment jawAlignment(const services::VehicleGeometry& geometry, const services::Pose& vehicle,
                          const Eigen::Vector3d& apple, double standoff) {
  JawAlignment a;
  a.yaw = services::yawOf(vehicle.orientation);
  const Eigen::Vector3d heading(std::cos(a.yaw), std::sin(a.yaw), 0.0);
  a.jaw = geometry.jawInWorld(vehicle.position, vehicle.orientation);
  a.goal = apple - standoff * heading;
  a.error = a.goal - a.jaw;
  a.airframe_goal = geometry.airframeForJaw(a.goal, a.yaw);
  return a;
}

}  // namespace dronebee::leaf_support
