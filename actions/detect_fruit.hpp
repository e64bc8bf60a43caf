#pragma once
#include "actions/timed_action.hpp"

namespace dronebee::actions {

/// Switches perception's mapping on (detector -> depth centroid -> instance map on every RGB-D
/// frame) with `min_confidence`, then observes for `observe_time` and at least `min_frames`
/// processed frames, and writes to `count` how many confirmed apples the map holds that are not
/// harvested yet (state seen or targeted). SUCCESS even when that is 0 (SelectTarget fails then).
/// FAILURE when the frames do not arrive before the timeout. Mapping is left on afterwards, on
/// halt and on timeout alike: the map keeps improving during servoing, and no motion is involved.
class DetectFruit final : public LeafAction<DetectFruit> {
 public:
  static constexpr const char* kDescription =
      "run the fruit detector into the instance map; count the apples not harvested yet";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedPerception | leaf_support::kNeedFruitMap;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override {}

 private:
  long frames_at_start_ = 0;
  double observe_time_ = 0.0;
  long min_frames_ = 0;
};

}  // namespace dronebee::actions
