#pragma once
// Registers the harvesting conditions (runtime/harvest_leaves.hpp registers these and
// the actions together).
#include <vector>

#include "bt_core/factory.hpp"
#include "leaf_support/leaf_registration.hpp"
#include "services/mission_services.hpp"

namespace dronebee::conditions {

/// IsHoverStable, HasTarget, TargetReached, IsGrasped, BatteryAbove, KillSwitchReleased,
/// LocalizationHealthy. Returns what was registered, with the services each needs.
std::vector<leaf_support::LeafSpec> registerHarvestConditions(bt::BehaviorTreeFactory& factory,
                                                              const services::MissionServices& services);

}  // namespace dronebee::conditions
