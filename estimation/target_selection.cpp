#include "estimation/target_selection.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "estimation/rig_occupancy.hpp"

namespace dronebee::estimation {

using services::FruitInstance;
using services::TargetQuery;

const std::vector<std::string>& targetPolicyNames() {
  static const std::vector<std::string> names = {"nearest", "lowest_first", "left_to_right"};
  return names;
}

namespace {

// Smaller is better.
std::function<double(const FruitInstance&)> policyScore(const TargetQuery& q) {
  if (q.policy == "nearest") {
    return [v = q.vehicle](const FruitInstance& i) { return (i.position - v).norm(); };
  }
  if (q.policy == "lowest_first") {
    return [](const FruitInstance& i) { return i.position.z(); };
  }
  if (q.policy == "left_to_right") {
    // FLU: +y is left, so the leftmost apple has the largest lateral coordinate.
    const Eigen::Vector2d left(-std::sin(q.yaw), std::cos(q.yaw));
    return [left, v = q.vehicle](const FruitInstance& i) { return -left.dot((i.position - v).head<2>()); };
  }
  std::string valid;
  for (const std::string& n : targetPolicyNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown target policy '" + q.policy + "' (valid: " + valid + ")");
}

}  // namespace

bool isCandidate(const FruitInstance& inst, const TargetQuery& q, const RigOccupancy* occupancy) {
  if (!inst.confirmed || inst.state != services::FruitState::kSeen) return false;
  if (inst.position.z() < q.min_height || inst.position.z() > q.max_height) return false;
  if ((inst.position - q.vehicle).norm() > q.max_range) return false;
  if (!occupancy || occupancy->empty()) return true;
  // Sight and approach both end at the apple, whose own voxels (and a voxel of slack for its
  // estimated radius) must not count against it.
  const double d = (inst.position - q.viewpoint).norm();
  const double own = inst.radius + occupancy->params().resolution + 2.0 * q.depth_noise_coeff * d * d;
  if (q.require_line_of_sight && !occupancy->isSegmentClear(q.viewpoint, inst.position, 0.0, inst.position, own)) {
    return false;
  }
  if (q.approach_clearance > 0 &&
      !occupancy->isSegmentClear(q.vehicle, inst.position, q.approach_clearance, inst.position, own)) {
    return false;
  }
  return true;
}

std::optional<int> selectTarget(const std::vector<FruitInstance>& instances, const TargetQuery& q,
                                const RigOccupancy* occupancy) {
  const auto score = policyScore(q);  // validates the name even when there is nothing to choose
  std::optional<int> best;
  double best_score = std::numeric_limits<double>::infinity();
  for (const FruitInstance& i : instances) {
    if (!isCandidate(i, q, occupancy)) continue;
    const double s = score(i);
    if (s < best_score || (s == best_score && best && i.id < *best)) {
      best_score = s;
      best = i.id;
    }
  }
  return best;
}

}  // namespace dronebee::estimation
