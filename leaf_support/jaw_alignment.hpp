#pragma once
// Where the jaw is relative to where it should be to take an apple: the jaw sits 0.84 m along
// the body x axis (services/vehicle_geometry.hpp), so visual servoing and TargetReached align the
// JAW, not the airframe, with the apple centre, `standoff` metres short of it along the heading.
#include <Eigen/Core>

#include "services/geometry.hpp"
#include "services/vehicle_geometry.hpp"

namespace dronebee::leaf_support {

struct JawAlignment {
  double yaw = 0.0;                                 // rad, vehicle heading
  Eigen::Vector3d jaw = Eigen::Vector3d::Zero();    // m, world, jaw centre now
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();   // m, world, where the jaw centre should be
  Eigen::Vector3d error = Eigen::Vector3d::Zero();  // m, world, goal - jaw
  /// Airframe position that puts the jaw at `goal` with the current heading.
  Eigen::Vector3d airframe_goal = Eigen::Vector3d::Zero();

  /// Every world axis of the error within `tolerance` (m).
  bool within(double tolerance) const { return error.cwiseAbs().maxCoeff() <= tolerance; }
};

JawAlignment jawAlignment(const services::VehicleGeometry& geometry, const services::Pose& vehicle,
                          const Eigen::Vector3d& apple, double standoff);

}  // namespace dronebee::leaf_support
