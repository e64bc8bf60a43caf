#include "runtime/harvest_leaves.hpp"

#include "actions/arm_motors.hpp"
#include "actions/deliver.hpp"
#include "actions/detect_fruit.hpp"
#include "actions/disarm.hpp"
#include "actions/grasp.hpp"
#include "actions/hold_standoff.hpp"
#include "actions/hover.hpp"
#include "actions/land.hpp"
#include "actions/mark_target.hpp"
#include "actions/next_viewpoint.hpp"
#include "actions/open_gripper.hpp"
#include "actions/preshape_jaw.hpp"
#include "actions/release.hpp"
#include "actions/retreat.hpp"
#include "actions/return_to_hover.hpp"
#include "actions/select_target.hpp"
#include "actions/take_off.hpp"
#include "actions/visual_servo.hpp"
#include "conditions/register_harvest_conditions.hpp"

namespace dronebee::runtime {

using leaf_support::registerLeaf;
using namespace actions;  // the leaf classes

std::vector<leaf_support::LeafSpec> registerHarvestNodesWithSpecs(bt::BehaviorTreeFactory& f,
                                                                  const services::MissionServices& s) {
  std::vector<leaf_support::LeafSpec> specs{
      registerLeaf<ArmMotors>(f, "ArmMotors", s),
      registerLeaf<TakeOff>(f, "TakeOff", s),
      registerLeaf<Hover>(f, "Hover", s),
      registerLeaf<DetectFruit>(f, "DetectFruit", s),
      registerLeaf<SelectTarget>(f, "SelectTarget", s),
      registerLeaf<OpenGripper>(f, "OpenGripper", s),
      registerLeaf<PreshapeJaw>(f, "PreshapeJaw", s),
      registerLeaf<VisualServo>(f, "VisualServo", s),
      registerLeaf<Grasp>(f, "Grasp", s),
      registerLeaf<Retreat>(f, "Retreat", s),
      registerLeaf<Deliver>(f, "Deliver", s),
      registerLeaf<Release>(f, "Release", s),
      registerLeaf<ReturnToHover>(f, "ReturnToHover", s),
      registerLeaf<Land>(f, "Land", s),
      registerLeaf<Disarm>(f, "Disarm", s),
      registerLeaf<MarkTarget>(f, "MarkTarget", s),
      registerLeaf<HoldStandoff>(f, "HoldStandoff", s),
      registerLeaf<NextViewpoint>(f, "NextViewpoint", s),
  };
  for (auto& c : conditions::registerHarvestConditions(f, s)) specs.push_back(std::move(c));
  return specs;
}

void registerHarvestNodes(bt::BehaviorTreeFactory& factory, const services::MissionServices& services) {
  registerHarvestNodesWithSpecs(factory, services);
}

}  // namespace dronebee::runtime
