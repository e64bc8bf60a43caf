#pragma once
#include <string>

#include "bt_core/leaf_nodes.hpp"
#include "leaf_support/sync_service_leaf.hpp"

namespace dronebee::actions {

/// The search of the rig, one step: marks what the camera sees from where the vehicle is now as
/// looked at, then writes the next viewpoint (x;y;z;yaw, by default to {observation_pose}, where
/// ReturnToHover flies to) and succeeds; fails, saying why, when the search has ended (the
/// region is covered, nothing more can be seen, or the view limit is spent). The region is the
/// mission's own parameter (the rig's front face as face_x;y_min;y_max;z_min;z_max, world), so
/// the search is the same on the simulator and on the drone. Synchronous.
class NextViewpoint final : public leaf_support::ServiceLeaf<NextViewpoint, bt::SyncActionNode> {
 public:
  static constexpr const char* kDescription = "look from here, then choose where to look at the rig from next";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedLocalization | leaf_support::kNeedSearch;
  NextViewpoint(const std::string& name, bt::NodeConfig config, const services::MissionServices& s);
  static bt::PortsList providedPorts();
  std::string failureReason() const override { return failure_; }

 protected:
  bt::NodeStatus tick() override;

 private:
  bt::NodeStatus fail(std::string why);
  std::string failure_;
};

}  // namespace dronebee::actions
