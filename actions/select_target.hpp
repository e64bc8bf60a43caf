#pragma once
#include "actions/timed_action.hpp"

namespace dronebee::actions {

/// Asks the instance map for the best unharvested apple under `policy`, seen from the vehicle's
/// current pose (camera position as viewpoint, airframe for reach, heading for left-to-right),
/// marks it targeted and writes its id to `target`. FAILURE when no apple qualifies or when the
/// policy is unknown: in the harvest loop that FAILURE means "nothing left" and ends the loop.
/// So an estimate that is not kOk right now (the SLAM-like pose stream goes stale for a few
/// tenths of a second now and then) is waited out, up to `timeout`, instead of failing: it once
/// ended a mission after 2 of 12 apples. A loss that lasts is the localization guard's to handle.
class SelectTarget final : public LeafAction<SelectTarget> {
 public:
  static constexpr const char* kDescription =
      "choose the next apple from the instance map and mark it targeted; FAILURE if none";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedLocalization | leaf_support::kNeedFruitMap;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus start() override { return select(); }
  bt::NodeStatus update() override { return select(); }
  void makeSafe() override {}  // nothing moves

 private:
  bt::NodeStatus select();
};

}  // namespace dronebee::actions
