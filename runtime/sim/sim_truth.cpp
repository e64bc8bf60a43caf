#include "runtime/sim/sim_truth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/simulator.hpp"

namespace dronebee::runtime {

const char* graspName(services::GraspKind kind) {
  switch (kind) {
    case services::GraspKind::kFull:
      return "full";
    case services::GraspKind::kPartial:
      return "partial";
    case services::GraspKind::kTrellis:
      return "trellis";
    case services::GraspKind::kNone:
      return "none";
  }
  return "none";
}

std::string describeMiss(const sim::Simulator& simulator) {
  const auto truth = simulator.groundTruth();
  const Eigen::Vector3d jaw = simulator.gripper().jaw_center;
  double best = 1e9;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (const auto& a : simulator.apples()) {
    if (a.status != services::AppleStatus::kOnStem && a.status != services::AppleStatus::kGripped) continue;
    const double d = (a.center - jaw).norm();
    if (d < best) {
      best = d;
      offset = truth.pose.orientation.conjugate() * (a.center - jaw);
    }
  }
  char buf[128];
  std::snprintf(buf, sizeof buf, "nearest apple %.3f m from the jaw (x %+.3f, y %+.3f, z %+.3f)", best, offset.x(),
                offset.y(), offset.z());
  return buf;
}

std::string crashCause(const services::VehicleState& truth) {
  if (truth.pose.position.z() < -0.2) return "crash: below the floor";
  const double tilt = std::acos(std::clamp((truth.pose.orientation * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
  if (tilt > 1.3) return "crash: tilted " + std::to_string(static_cast<int>(tilt * 57.3)) + " deg";
  return "";
}

}  // namespace dronebee::runtime
