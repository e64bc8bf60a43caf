#pragma once
// `dronebee run --telemetry OUT.csv`: the flight as a table for a plotting tool (pandas, gnuplot,
// a spreadsheet), one row per MissionTelemetry sample: true and estimated position, true velocity
// and attitude, the autopilot command, battery, and the running leaf. Angles in degrees here
// only, the rest SI. The rosbag (--bag) holds the same and more, but needs ROS to read.
#include <ostream>

#include "runtime/sim/sim_mission.hpp"

namespace dronebee::runtime {

class TelemetryCsv {
 public:
  /// Writes the header row at once.
  explicit TelemetryCsv(std::ostream& out);
  void write(const MissionTelemetry& sample);

  static const char* header();

 private:
  std::ostream& out_;
};

}  // namespace dronebee::runtime
