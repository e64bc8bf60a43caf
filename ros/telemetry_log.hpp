#pragma once
// What `dronebee run --bag` records besides the tree: the telemetry SimMission hands out
// (RunOptions::on_telemetry, 10 Hz) as numeric series and standard messages, the detector's
// output, the fruit map at 2 Hz, and at the end the harvest summary. Shared by the CLI and the
// mission benchmark. ROS-free header. Once a second it records the report so far
// (ProgressReport): a killed run still has one.
#include "bt_core/clock.hpp"
#include "ros/mission_recorder.hpp"
#include "ros/progress_report.hpp"
#include "runtime/mission_report.hpp"
#include "runtime/sim/sim_mission.hpp"

namespace dronebee::ros {

class TelemetryLog {
 public:
  /// Turns on the mission's detection copies; `recorder` and `mission` must outlive this.
  TelemetryLog(MissionRecorder& recorder, runtime::SimMission& mission);
  void onTelemetry(const runtime::MissionTelemetry& t);
  /// The summary as `report.print` writes it, and the JSON (topic /mission_report, latched).
  void onReport(const runtime::MissionReport& report);

 private:
  MissionRecorder& recorder_;
  runtime::SimMission& mission_;
  ProgressReport progress_;
  bt::Nanoseconds next_map_ = 0;
};

}  // namespace dronebee::ros
