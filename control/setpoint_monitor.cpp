#include "control/setpoint_monitor.hpp"

#include <algorithm>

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
  if (hold > window_) return false;       // the history cannot show it
  if (now - hold < since_) return false;  // the setpoint is younger than the hold time
  // Judge every record of the hold window and at least the newest one: on the drone the state is
  // stamped by its (older) IMU sample, so with a short hold the window can hold no record at all
  // and the setpoint would count as reached on no evidence.
  const bt::Nanoseconds start = std::min(now - hold, history_.back().stamp);
  if (start < since_) return false;  // the newest record is against the previous setpoint
  for (auto it = history_.rbegin(); it != history_.rend() && it->stamp >= start; ++it) {
    if (it->position > tolerance.position || it->velocity > tolerance.velocity || it->yaw > tolerance.yaw) {
      return false;
    }
  }
  return true;
}

}  // namespace dronebee::control
