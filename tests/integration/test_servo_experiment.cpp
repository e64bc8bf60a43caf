// Exp "servo" in the simulator, short: the apple on the stick moved sideways (y) for one period on
// a fixed seed. A loose bound that catches a broken loop (a sign error or a vehicle that does not
// follow: standing still, 10 cm of sinusoidal motion is 6.4 cm of mean deviation; a diverging
// loop loses the apple or crashes), not the tuned result (docs/mission/servo.md has that, and why
// x and z trials can still lose the apple: the instance map's fusion lags a moving apple).
#include <gtest/gtest.h>

#include <sstream>

#include "experiments/harvest/servo_experiment.hpp"
#include "runtime/mission_config.hpp"

namespace dronebee::experiments {
namespace {

TEST(ServoExperiment, TheJawFollowsTheAppleMovedSideways) {
  const runtime::MissionConfig base =
      runtime::loadMissionConfig(std::string(DRONEBEE_SOURCE_DIR) + "/configs/missions/harvest_sim.yaml");
  ServoExperimentParams p;
  p.cycles = 1;
  const ServoTrial t = runServoTrial(base, p, 'y', 12);
  ASSERT_TRUE(t.error.empty()) << t.error;
  ASSERT_GT(t.stats.n, 900);             // 10 s at 100 Hz
  EXPECT_LT(t.stats.mean().y(), 0.055);  // m, moved axis
  EXPECT_LT(t.stats.max.y(), 0.12);
  EXPECT_LT(t.stats.mean().x(), 0.02);
  EXPECT_LT(t.stats.mean().z(), 0.02);
  EXPECT_LT(t.stats.yawMean(), 0.05);  // rad

  const auto groups = summarizeServo({t});
  ASSERT_EQ(groups.size(), 4u);
  EXPECT_EQ(groups[1].trials, 1);
  EXPECT_EQ(groups[3].failed, 0);
  std::ostringstream table;
  printServoSummary(groups, table);
  EXPECT_NE(table.str().find("moved in y"), std::string::npos);
  EXPECT_NE(servoToJson(p, {t}, groups).find("\"y_mean_cm\""), std::string::npos);
  const std::string csv = servoToCsv({t}, groups);
  EXPECT_EQ(csv.rfind("row,axis,seed", 0), 0u);
  EXPECT_NE(csv.find("\ntrial,y,12,1,0,"), std::string::npos);
  EXPECT_NE(csv.find("\ngroup,all,,1,0,"), std::string::npos);
}

}  // namespace
}  // namespace dronebee::experiments
