// The `dronebee run --telemetry` table: one header, one row per sample, columns that line up.
#include "runtime/sim/telemetry_csv.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace dronebee::runtime {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      cells.emplace_back();
    else
      cells.back() += c;
  }
  return cells;
}

TEST(TelemetryCsv, WritesTheHeaderThenOneAlignedRowPerSampleWithAnglesInDegrees) {
  std::ostringstream out;
  TelemetryCsv csv(out);
  MissionTelemetry s;
  s.sim_time_s = 12.5;
  s.position_truth = {0.9, -0.25, 1.1};
  s.truth.pose.position = s.position_truth;
  s.truth.velocity = {0.1, 0.0, -0.2};
  // pitched 10 deg nose down about body y, heading 90 deg
  s.truth.pose.orientation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitY());
  s.position_estimate = {0.91, -0.24, 1.09};
  s.command.pitch = -5 * M_PI / 180;
  s.thrust_percent = 28.5;
  s.battery_soc = 0.93;
  s.active_leaf = "Harvest/pick/Deliver";
  csv.write(s);

  std::istringstream in(out.str());
  std::string header, row, extra;
  ASSERT_TRUE(std::getline(in, header));
  ASSERT_TRUE(std::getline(in, row));
  EXPECT_FALSE(std::getline(in, extra));
  const auto names = splitCsv(header);
  const auto cells = splitCsv(row);
  ASSERT_EQ(names.size(), cells.size());
  auto at = [&](const std::string& name) {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return cells[i];
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_DOUBLE_EQ(std::stod(at("t")), 12.5);
  EXPECT_DOUBLE_EQ(std::stod(at("y")), -0.25);
  EXPECT_DOUBLE_EQ(std::stod(at("vz")), -0.2);
  EXPECT_NEAR(std::stod(at("pitch_deg")), 10.0, 1e-3);
  EXPECT_NEAR(std::stod(at("roll_deg")), 0.0, 1e-3);
  EXPECT_NEAR(std::stod(at("yaw_deg")), 90.0, 1e-3);
  EXPECT_NEAR(std::stod(at("cmd_pitch_deg")), -5.0, 1e-3);
  EXPECT_DOUBLE_EQ(std::stod(at("est_x")), 0.91);
  EXPECT_DOUBLE_EQ(std::stod(at("thrust_percent")), 28.5);
  EXPECT_EQ(at("leaf"), "Harvest/pick/Deliver");
}

}  // namespace
}  // namespace dronebee::runtime
