#pragma once
// Composite mass, centre of mass and inertia of rigid parts, about the airframe origin.
#include <vector>

#include <Eigen/Core>

#include "description/vehicle_params.hpp"

namespace dronebee::sim {

struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();             // m, body
  Eigen::Matrix3d inertia_origin = Eigen::Matrix3d::Zero();  // kg m^2 about the origin
};

/// Inertia about a point displaced by `offset` from the CoM (parallel-axis theorem).
Eigen::Matrix3d parallelAxis(const Eigen::Matrix3d& inertia_com, double mass, const Eigen::Vector3d& offset);

/// A solid sphere (an apple) as a rigid part.
description::RigidPart solidSphere(double mass, double radius, const Eigen::Vector3d& center);

MassProperties combine(const std::vector<description::RigidPart>& parts);

}  // namespace dronebee::sim
