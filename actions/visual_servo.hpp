#pragma once
#include "actions/timed_action.hpp"

namespace dronebee::actions {

/// Approaches apple `target` so that the JAW centre (0.84 m ahead of the airframe) comes to the
/// apple centre, `standoff` short of it along the heading, in two stages:
///  - far away (the jaw more than `approach_distance` + 2 cm short of its goal) it flies a
///    straight line (FlightControl::goTo, bounded speed and acceleration) to the pre-grasp point
///    `approach_distance` short of the goal along the heading, re-planned when the target's
///    estimate moves more than `replan_distance`; within `handover` of that point and slower than
///    `handover_speed` it servos:
///  - every tick it reads the target from
/// perception (the colour track, or the instance map's fused estimate while the track is lost)
/// and flies a per-axis setpoint: x in velocity mode toward the goal (speed proportional to the
/// jaw's x error, at most `approach_speed`), y and z in position mode where they align the jaw,
/// yaw held at the heading it started with. SUCCESS when the jaw has been within `tolerance` on
/// every axis for `stable_time` (then it holds position). FAILURE when perception cannot track the
/// id or loses the target altogether (no track and no map estimate): it holds position. Every
/// exit, halt and timeout included, stops tracking; halt and timeout hold position.
///
/// Trellis wood: the apple hangs against the rig, so the wood lies about one radius behind its
/// centre, and fingers that reach `finger_reach` past the jaw centre touch it when the jaw comes
/// to the centre of a small apple. With `tip_clearance` >= 0 the standoff grows to
/// finger_reach + tip_clearance - radius (the target's estimated radius; at most `max_standoff`,
/// so the apple still ends up inside the fingers), which keeps the tips that far short of the
/// apple's far side.
class VisualServo final : public LeafAction<VisualServo> {
 public:
  static constexpr const char* kDescription = "bring the jaw to the target apple: velocity in x, position in y and z";
  static constexpr leaf_support::ServiceSet kServices =
      leaf_support::kNeedFlight | leaf_support::kNeedLocalization | leaf_support::kNeedPerception;
  /// Default slow-down gain of the x velocity near the goal [1/s] (port `gain`).
  static constexpr double kApproachGain = 1.0;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override;

 private:
  int target_ = 0;
  double standoff_ = 0.0, speed_ = 0.0, tolerance_ = 0.0, stable_time_ = 0.0, gain_ = kApproachGain, z_gain_ = 0.0;
  double finger_reach_ = 0.0, tip_clearance_ = -1.0, max_standoff_ = 0.0;
  double yaw_ = 0.0;
  bt::Nanoseconds within_since_ = -1;
  // first stage: the line to the pre-grasp point
  double approach_distance_ = 0.0, replan_distance_ = 0.0, handover_ = 0.0, handover_speed_ = 0.0;
  bool approaching_ = false, line_planned_ = false;
  Eigen::Vector3d line_goal_ = Eigen::Vector3d::Zero();
};

}  // namespace dronebee::actions
