#include "control/setpoint_monitor.hpp"

namespace dronebee::control {

void SetpointMonitor::restart(bt::Nanoseconds stamp) {
  since_ = stamp;
  history_.clear();
}

void SetpointMonitor::record(const TrackingError& error) {
  history_.push_back(error);
  while (!history_.empty() && history_.front().stamp < error.stamp - window_) history_.pop_front();
}

bool SetpointMonitor::reached(const services::SetpointTolerance& tolerance, bt::Nanoseconds now,
                              bt::Nanoseconds max_age) const {
  if (history_.empty() || now - history_.back().stamp > max_age) return false;
  const bt::Nanoseconds hold = bt::fromSeconds(tolerance.hold_time);
  if (hold > window_) return false;  // the history cannot show it
  const bt::Nanoseconds start = now - hold;
  if (start < since_) return false;  // the setpoint is younger than the hold time
  for (auto it = history_.rbegin(); it != history_.rend() && it->stamp >= start; ++it) {
    if (it->position > tolerance.position || it->velocity > tolerance.velocity ||
        it->yaw > tolerance.yaw) {
      return false;
    }
  }
  return true;
}

}  // namespace dronebee::control
