#pragma once
// "Setpoint reached and stable within tolerance for a time": the controller records each step's
// tracking errors with its stamp; a query with any tolerance scans back over the last hold_time.
// Time comes from the stamps and the injected clock only.
#include <deque>

#include "bt_core/clock.hpp"
#include "services/flight_control.hpp"

namespace dronebee::control {

struct TrackingError {
  bt::Nanoseconds stamp = 0;
  double position = 0.0;  // m, largest over the position-mode axes (0 if none)
  double velocity = 0.0;  // m/s, largest over all translational axes
  double yaw = 0.0;       // rad, 0 in yaw velocity mode
};

class SetpointMonitor {
 public:
  /// Keeps at most `window` of history; longer hold times can never be satisfied.
  explicit SetpointMonitor(bt::Nanoseconds window) : window_(window) {}

  /// A new setpoint: earlier errors were against another target and no longer count.
  void restart(bt::Nanoseconds stamp);
  void record(const TrackingError& error);
  /// True when every record in [now - hold_time, now], and at least the newest record, is within
  /// tolerance, the records reach back to at least now - hold_time since the restart, and the
  /// newest is not older than `max_age` (a controller that stopped stepping has reached nothing).
  bool reached(const services::SetpointTolerance& tolerance, bt::Nanoseconds now, bt::Nanoseconds max_age) const;

 private:
  bt::Nanoseconds window_;
  bt::Nanoseconds since_ = 0;
  std::deque<TrackingError> history_;
};

}  // namespace dronebee::control
