#include "conditions/register_harvest_conditions.hpp"

#include "conditions/battery_above.hpp"
#include "conditions/has_target.hpp"
#include "conditions/is_grasped.hpp"
#include "conditions/is_hover_stable.hpp"
#include "conditions/kill_switch_released.hpp"
#include "conditions/localization_healthy.hpp"
#include "conditions/target_reached.hpp"

namespace dronebee::conditions {

std::vector<LeafSpec> registerHarvestConditions(bt::BehaviorTreeFactory& f,
                                                const services::MissionServices& s) {
  return {registerLeaf<IsHoverStable>(f, "IsHoverStable", s),
          registerLeaf<HasTarget>(f, "HasTarget", s),
          registerLeaf<TargetReached>(f, "TargetReached", s),
          registerLeaf<IsGrasped>(f, "IsGrasped", s),
          registerLeaf<BatteryAbove>(f, "BatteryAbove", s),
          registerLeaf<KillSwitchReleased>(f, "KillSwitchReleased", s),
          registerLeaf<LocalizationHealthy>(f, "LocalizationHealthy", s)};
}

}  // namespace dronebee::conditions
