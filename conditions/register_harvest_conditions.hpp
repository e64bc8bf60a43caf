#pragma once
// Registers the harvesting conditions (actions/register_harvest_nodes.hpp registers these and
// the actions together).
#include <vector>

#include "bt_core/factory.hpp"
#include "conditions/leaf_registration.hpp"
#include "services/mission_services.hpp"

namespace dronebee::conditions {

/// IsHoverStable, HasTarget, TargetReached, IsGrasped, BatteryAbove, KillSwitchReleased,
/// LocalizationHealthy. Returns what was registered, with the services each needs.
std::vector<LeafSpec> registerHarvestConditions(bt::BehaviorTreeFactory& factory,
                                                const services::MissionServices& services);

}  // namespace dronebee::conditions
