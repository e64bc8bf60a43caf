#pragma once
// The gripper's state judged from the stroke feedback alone, as on the drone (the P16-P's
// potentiometer voltage): moving, open, partly open, holding something, or closed on nothing.
#include <deque>

#include "services/gripper.hpp"
#include "services/gripper_feedback.hpp"

namespace dronebee::control {

struct GripperJudgeParams {
  double stroke_max = 0.10;       // m
  double settle_window = 0.15;    // s: the stroke is settled when it moved less than...
  double settle_motion = 0.0015;  // m over the window
  double open_margin = 0.003;     // m from 0 counts as open
  double closed_margin = 0.004;   // m from stroke_max counts as closed (nothing caught)
};

/// Classifies the gripper from feedback samples (the onboard gripper service runs one).
class GripperJudge {
 public:
  explicit GripperJudge(GripperJudgeParams p = {}) : p_(p) {}
  void onFeedback(const services::GripperFeedback& f);
  /// A new target at `stamp`: the state is "moving" until a full settle window of feedback taken
  /// after the command is in (the actuator may not have started yet when the next tick looks).
  void onCommand(double target, bt::Nanoseconds stamp) {
    if (target != target_) command_stamp_ = stamp;
    target_ = target;
  }
  services::GripperStatus status() const;

 private:
  GripperJudgeParams p_;
  double target_ = 0.0;
  bt::Nanoseconds command_stamp_ = 0;
  std::deque<services::GripperFeedback> window_;
};

}  // namespace dronebee::control
