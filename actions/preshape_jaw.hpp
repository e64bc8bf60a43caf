#pragma once
#include "actions/gripper_action.hpp"

namespace dronebee::actions {

/// Opens the jaw only as far as the target apple needs: to the stroke whose fingertip circle is
/// the apple's radius (the instance map's estimate) plus `margin`. The jaw then closes from
/// there in a fraction of the time it takes from fully open (the actuator moves 40 mm/s, and the
/// circle shrinks 0.78 mm per mm of stroke): about 0.5 s saved for a 4.5 cm apple. The margin
/// must cover the servo's per-axis tolerance and the radius estimate's error, or the fingertips
/// would meet the apple on the way in. It opens fully instead when it knows no radius (unknown
/// id, or none estimated) and when the jaw is already within `min_distance` of the apple by the
/// map's estimate (closing the fingers at the apple catches it, or the wood behind it); and it
/// opens fully, too, when the jaw comes that close while the fingers are still closing toward the
/// fit (the approach line can bring the jaw to the apple in 1.5 s, about what closing from fully
/// open to a fit takes: in a crowded rig the fingers met an apple on the way in).
/// SUCCESS when the stroke settles there (open or partly open); FAILURE at once when, closing
/// toward it, the jaw stops short: the fingers met something, and the vehicle must not fly on
/// with it (in a campaign that is how apples were pulled off and dropped on a retry). Meant to
/// run beside the approach (a Parallel with VisualServo), so it costs no time of its own. Halt
/// or timeout stops the jaw where it is. Whether the harvest tree uses it: docs/mission/README.md.
class PreshapeJaw final : public LeafAction<PreshapeJaw, GripperAction> {
 public:
  static constexpr const char* kDescription = "open the jaw to fit the target apple (radius + margin)";
  static constexpr leaf_support::ServiceSet kServices =
      leaf_support::kNeedGripper | leaf_support::kNeedFruitMap | leaf_support::kNeedLocalization;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus start() override;
  void command() override;
  std::optional<bool> settled(const services::GripperStatus& status, std::string& why) override;

 private:
  bool jawNear(const services::FruitInstance& apple);  // within min_distance, by the estimate

  int target_ = -1;
  double min_distance_ = 0.0;  // m
  double stroke_ = 0.0;        // m, commanded
  double from_stroke_ = 0.0;   // m, where the jaw was when the leaf started
};

}  // namespace dronebee::actions
