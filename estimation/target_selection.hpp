#pragma once
// Which apple to pick next. Every policy first filters to the apples that can be harvested now
// (confirmed, state seen, within reach, in line of sight when an occupancy map is given), then
// ranks them by name:
//   "nearest"       the paper's rule: the apple closest to the vehicle in the line of sight
//   "lowest_first"  lowest centre first (what is picked low cannot fall onto what hangs below)
//   "left_to_right" as seen from the vehicle's heading, leftmost first (a tidy sweep of a row)
#include <optional>
#include <string>
#include <vector>

#include "services/fruit_map.hpp"

namespace dronebee::estimation {

class RigOccupancy;

/// The policy names accepted by selectTarget, in a stable order.
const std::vector<std::string>& targetPolicyNames();

/// Whether `inst` passes the reach / state / sight filters of `query`. `occupancy` may be null.
bool isCandidate(const services::FruitInstance& inst, const services::TargetQuery& query,
                 const RigOccupancy* occupancy);

/// Best candidate's id, or none. Throws std::invalid_argument naming the valid policies for an
/// unknown policy. Ties go to the lower id, so the choice is deterministic.
std::optional<int> selectTarget(const std::vector<services::FruitInstance>& instances,
                                const services::TargetQuery& query, const RigOccupancy* occupancy);

}  // namespace dronebee::estimation
