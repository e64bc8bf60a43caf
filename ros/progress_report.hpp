#pragma once
// The mission report while the mission flies: every `period` of the mission's clock, the onboard
// half of the report (what the drone knows: tree status, attempts, map, battery; no ground truth)
// goes to the recorder's /mission_progress topic. A run that is killed, or crashes, before its
// final report therefore leaves its report up to the last period in the bag; `dronebee review`
// prints it when the final one is missing. Used by `dronebee run --bag` (TelemetryLog) and
// dronebee_mission. ROS-free header.
#include "bt_core/clock.hpp"
#include "ros/mission_recorder.hpp"

namespace dronebee::runtime {
class MissionCore;
}

namespace dronebee::ros {

/// The outcome a progress report carries (the final report's is SUCCESS, FAILURE, ...).
inline constexpr const char* kProgressOutcome = "in progress";

class ProgressReport {
 public:
  /// `recorder` and `core` must outlive this.
  ProgressReport(MissionRecorder& recorder, const runtime::MissionCore& core,
                 bt::Nanoseconds period = bt::kNanosPerSecond);
  /// Call as often as convenient (each control period, each telemetry sample): records a report
  /// when `now` has reached the next period (the first call records one).
  void update(bt::Nanoseconds now);

 private:
  MissionRecorder& recorder_;
  const runtime::MissionCore& core_;
  bt::Nanoseconds period_;
  bt::Nanoseconds next_ = 0;
  bool first_ = true;
};

}  // namespace dronebee::ros
