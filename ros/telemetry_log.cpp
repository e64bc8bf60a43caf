#include "ros/telemetry_log.hpp"

#include <sstream>

#include "runtime/mission_core.hpp"

namespace dronebee::ros {

TelemetryLog::TelemetryLog(MissionRecorder& recorder, runtime::SimMission& mission)
    : recorder_(recorder), mission_(mission), progress_(recorder, mission.core()) {
  mission_.core().recordDetections(true);
}

void TelemetryLog::onTelemetry(const runtime::MissionTelemetry& t) {
  const bt::Nanoseconds stamp = bt::fromSeconds(t.sim_time_s);
  const Eigen::Vector3d err = t.position_estimate - t.position_truth;
  recorder_.logSample("position_error", stamp, err.norm());
  recorder_.logSample("position_z", stamp, t.position_truth.z());
  recorder_.logSample("thrust_percent", stamp, t.thrust_percent);
  recorder_.logSample("battery_soc", stamp, t.battery_soc);
  recorder_.logSample("battery_voltage", stamp, t.battery_voltage);
  // The vehicle in standard messages: the topics dronebee_sim and dronebee_mission publish live
  // (ros/nodes/topics.hpp), so bags of both read the same way.
  const bool localized = t.estimate.health != services::LocalizationHealth::kUninitialized;
  recorder_.logPose("true_pose", stamp, t.truth.pose);
  if (localized) {
    recorder_.logPose("estimated_pose", stamp, t.estimate.state.pose);
    recorder_.logOdometry(stamp, t.estimate);
  }
  recorder_.logCommand(stamp, t.command, localized, mission_.core().phase() != services::FlightPhase::kDisarmed);
  recorder_.logBattery(stamp, t.battery);
  for (const auto& d : mission_.core().takeDetections())
    recorder_.logDetections(d.stamp, d.detections, mission_.core().detectorName());
  if (stamp >= next_map_) {  // 2 Hz: a MarkerArray of every instance is the largest record
    recorder_.logFruitMap(stamp, mission_.core().fruitMap().instances(true));
    next_map_ = stamp + bt::fromSeconds(0.5);
  }
  progress_.update(stamp);
}

void TelemetryLog::onReport(const runtime::MissionReport& report) {
  std::ostringstream summary;
  report.print(summary);
  recorder_.logReport(bt::fromSeconds(report.sim_time_s), report.outcome, summary.str(), report.toJson());
}

}  // namespace dronebee::ros
