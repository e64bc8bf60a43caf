#include "conditions/register_harvest_conditions.hpp"

#include "conditions/battery_above.hpp"
#include "conditions/has_target.hpp"
#include "conditions/is_grasped.hpp"
#include "conditions/is_hover_stable.hpp"
#include "conditions/kill_switch_released.hpp"
#include "conditions/localization_healthy.hpp"
#include "conditions/target_reached.hpp"

namespace dronebee::conditions {

std::vector<leaf_support::LeafSpec> registerHarvestConditions(bt::BehaviorTreeFactory& f,
                                                              const services::MissionServices& s) {
  return {leaf_support::registerLeaf<IsHoverStable>(f, "IsHoverStable", s),
          leaf_support::registerLeaf<HasTarget>(f, "HasTarget", s),
          leaf_support::registerLeaf<TargetReached>(f, "TargetReached", s),
          leaf_support::registerLeaf<IsGrasped>(f, "IsGrasped", s),
          leaf_support::registerLeaf<BatteryAbove>(f, "BatteryAbove", s),
          leaf_support::registerLeaf<KillSwitchReleased>(f, "KillSwitchReleased", s),
          leaf_support::registerLeaf<LocalizationHealthy>(f, "LocalizationHealthy", s)};
}

}  // namespace dronebee::conditions
