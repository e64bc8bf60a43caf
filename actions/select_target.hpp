#pragma once
#include "bt_core/leaf_nodes.hpp"
#include "conditions/service_leaf.hpp"

namespace dronebee::actions {

/// Asks the instance map for the best unharvested apple under `policy`, seen from the vehicle's
/// current pose (camera position as viewpoint, airframe for reach, heading for left-to-right),
/// marks it targeted and writes its id to `target`. FAILURE when no apple qualifies, when the
/// policy is unknown, or when localization is not kOk. Synchronous.
class SelectTarget final : public conditions::ServiceLeaf<SelectTarget, bt::SyncActionNode> {
 public:
  static constexpr const char* kDescription =
      "choose the next apple from the instance map and mark it targeted; FAILURE if none";
  static constexpr conditions::ServiceSet kServices = conditions::kNeedLocalization | conditions::kNeedFruitMap;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::actions
