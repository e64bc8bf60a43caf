#include "control/gripper_judge.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::control {

void GripperJudge::onFeedback(const services::GripperFeedback& f) {
  window_.push_back(f);
  const bt::Nanoseconds keep = bt::fromSeconds(p_.settle_window);
  while (window_.size() > 2 && f.stamp - window_.front().stamp > keep) window_.pop_front();
}

services::GripperStatus GripperJudge::status() const {
  services::GripperStatus s;
  s.target = target_;
  s.stroke_max = p_.stroke_max;
  if (window_.empty()) return s;
  s.stamp = window_.back().stamp;
  s.stroke = window_.back().stroke;
  double lo = s.stroke, hi = s.stroke;
  for (const auto& f : window_) {
    lo = std::min(lo, f.stroke);
    hi = std::max(hi, f.stroke);
  }
  const bool spans_window = window_.front().stamp >= command_stamp_ &&
                            window_.back().stamp - window_.front().stamp >= bt::fromSeconds(p_.settle_window) * 9 / 10;
  const bool settled = spans_window && hi - lo < p_.settle_motion;
  const bool told_to_close = target_ >= p_.stroke_max - p_.closed_margin;
  if (!settled) {
    s.state = services::GripState::kMoving;
  } else if (told_to_close) {
    // Told to close and stopped: fully closed means nothing was caught; anywhere short of it
    // (even at the open end, when a big apple sits against a finger) something blocks the jaw.
    s.state = s.stroke >= p_.stroke_max - p_.closed_margin ? services::GripState::kClosedEmpty
                                                           : services::GripState::kHolding;
  } else if (s.stroke <= p_.open_margin) {
    s.state = services::GripState::kOpen;
  } else {
    s.state = services::GripState::kPartlyOpen;
  }
  return s;
}

}  // namespace dronebee::control
