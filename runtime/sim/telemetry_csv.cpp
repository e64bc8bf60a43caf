#include "runtime/sim/telemetry_csv.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace dronebee::runtime {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Roll and pitch (ZYX) of a body->world rotation.
void rollPitchOf(const Eigen::Quaterniond& q, double& roll, double& pitch) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  roll = std::atan2(r(2, 1), r(2, 2));
  pitch = std::asin(std::max(-1.0, std::min(1.0, -r(2, 0))));
}

// A leaf path never holds a comma or a quote today; quote it anyway so a renamed node cannot
// shift the columns.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

const char* TelemetryCsv::header() {
  return "t,x,y,z,vx,vy,vz,roll_deg,pitch_deg,yaw_deg,est_x,est_y,est_z,est_sigma,cmd_roll_deg,"
         "cmd_pitch_deg,thrust_percent,battery_soc,battery_voltage,leaf";
}

TelemetryCsv::TelemetryCsv(std::ostream& out) : out_(out) {
  out_ << header() << "\n";
}

void TelemetryCsv::write(const MissionTelemetry& s) {
  double roll = 0, pitch = 0;
  rollPitchOf(s.truth.pose.orientation, roll, pitch);
  const auto& p = s.position_truth;
  const auto& v = s.truth.velocity;
  const auto& e = s.position_estimate;
  char row[512];
  std::snprintf(row, sizeof row,
                "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.5f,%.3f,",
                s.sim_time_s, p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), roll * kDeg, pitch * kDeg,
                services::yawOf(s.truth.pose.orientation) * kDeg, e.x(), e.y(), e.z(), s.estimate.position_sigma,
                s.command.roll * kDeg, s.command.pitch * kDeg, s.thrust_percent, s.battery_soc, s.battery_voltage);
  out_ << row << quoted(s.active_leaf) << "\n";
}

}  // namespace dronebee::runtime
