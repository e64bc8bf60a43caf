#pragma once
// Registers every harvesting leaf (the actions of actions/ and the conditions of conditions/) on
// a factory, bound to one configuration's services. Every leaf is registered whatever services
// exist; a leaf whose service is missing (a null pointer in MissionServices) fails the BUILD of
// any tree that uses it, with a BuildError naming the file, line, leaf and missing service. So a
// mission tree loads only when every leaf it uses can run in the chosen configuration, before
// take-off.
#include <vector>

#include "bt_core/factory.hpp"
#include "leaf_support/leaf_registration.hpp"
#include "services/mission_services.hpp"

namespace dronebee::runtime {

/// Actions: ArmMotors, TakeOff, Hover, DetectFruit, SelectTarget, OpenGripper, VisualServo, Grasp,
/// Retreat, Deliver, Release, ReturnToHover, Land, Disarm, MarkTarget; conditions: IsHoverStable,
/// HasTarget, TargetReached, IsGrasped, BatteryAbove, KillSwitchReleased, LocalizationHealthy.
/// `services` is copied (it is a bundle of pointers): the services must outlive the trees.
void registerHarvestNodes(bt::BehaviorTreeFactory& factory, const services::MissionServices& services);

/// The same registration, returning each leaf's ID and the services it needs (for reports and
/// for the runtime's pre-flight check).
std::vector<leaf_support::LeafSpec> registerHarvestNodesWithSpecs(bt::BehaviorTreeFactory& factory,
                                                                  const services::MissionServices& services);

}  // namespace dronebee::runtime
