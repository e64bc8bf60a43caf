#pragma once
#include "actions/fly_to_action.hpp"

namespace dronebee::actions {

/// Pulls straight back, `distance` along -body x at the current height and heading, to detach the
/// grasped apple from its stem. A jaw closed on trellis wood tethers the vehicle to the rig (the
/// paper's failure mode, which the stroke alone does not tell from an apple): when the airframe
/// has moved less than `stuck_distance` `stuck_time` after the pull began, the leaf fails at once
/// ("held fast") instead of pulling until the timeout, so the mission can open the jaw and go on.
/// An apple on its stem lets the vehicle move freely until the stem lets go (a few cm). Arrival is
/// judged on position only (within `tolerance` of the goal, at any speed): the pull need not stop
/// before Deliver flies on, so a goal beyond the tolerance both pulls harder (the controller's
/// speed demand grows with the distance) and ends the leaf as soon as the apple must be off. Halt
/// or timeout holds position.
class Retreat final : public LeafAction<Retreat, FlyToAction> {
 public:
  static constexpr const char* kDescription = "pull back along -body x to detach the apple";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight | leaf_support::kNeedLocalization;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  std::optional<Goal> goal() override;
  std::optional<services::SetpointTolerance> arrival() override;
  void commanded(const Goal& goal) override;
  bt::NodeStatus update() override;

 private:
  Eigen::Vector3d from_ = Eigen::Vector3d::Zero();
  bt::Nanoseconds pulled_at_ = 0;
  bool pulling_ = false;
  double stuck_time_ = 0.0, stuck_distance_ = 0.0;
};

}  // namespace dronebee::actions
