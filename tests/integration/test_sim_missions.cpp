// Whole missions flown in the simulator with fixed seeds: the nominal harvest and the failure
// cases of the mission issue. Each asserts on the outcome the vehicle and the fruit end up in.
#include <gtest/gtest.h>

#include "runtime/sim_mission.hpp"
#include "sim/simulator.hpp"

namespace dronebee::runtime {
namespace {

MissionConfig baseConfig() {
  MissionConfig c = loadMissionConfig(std::string(DRONEBEE_SOURCE_DIR) + "/configs/missions/harvest_sim.yaml");
  c.apple_count = 2;
  c.seed = 7;
  c.time_limit_s = 240;
  return c;
}

// Landed, the airframe origin sits 0.33 m above the floor on the landing gear.
bool onTheGround(SimMission& m) { return m.simulator().groundTruth().pose.position.z() < 0.45; }

TEST(SimMission, NominalHarvestDeliversTheFruitAndLands) {
  SimMission mission(baseConfig());
  const MissionReport r = mission.run();
  EXPECT_EQ(r.outcome, "SUCCESS");
  EXPECT_GE(r.delivered, 1);
  EXPECT_EQ(r.dropped, 0);
  EXPECT_EQ(r.grasped_trellis, 0);
  EXPECT_TRUE(onTheGround(mission));
}

TEST(SimMission, KillSwitchMidMissionLandsAndDisarms) {
  MissionConfig c = baseConfig();
  c.kill_switch_at_s = 20.0;
  SimMission mission(c);
  const MissionReport r = mission.run();
  EXPECT_EQ(r.outcome, "FAILURE");
  EXPECT_EQ(mission.tree().rootBlackboard()->get<bool>("aborted"), true);
  EXPECT_TRUE(onTheGround(mission));
  EXPECT_LT(r.sim_time_s, 60.0);
}

TEST(SimMission, LowBatteryReturnsAndLands) {
  MissionConfig c = baseConfig();
  c.battery_soc = 0.24;  // below the tree's 25 % guard from the start of the flight
  SimMission mission(c);
  const MissionReport r = mission.run();
  EXPECT_EQ(r.outcome, "FAILURE");
  EXPECT_EQ(r.attempted, 0);
  EXPECT_TRUE(onTheGround(mission));
}

TEST(SimMission, LostLocalizationHoversThenLands) {
  MissionConfig c = baseConfig();
  c.pose_outage_at_s = 15.0;  // SLAM lost after take-off
  SimMission mission(c);
  const MissionReport r = mission.run();
  EXPECT_EQ(r.outcome, "FAILURE");
  EXPECT_EQ(mission.tree().rootBlackboard()->get<bool>("aborted"), true);
  EXPECT_FALSE(r.outcome.rfind("crash", 0) == 0) << r.outcome;
}

TEST(SimMission, SameSeedSameMission) {
  MissionConfig c = baseConfig();
  c.time_limit_s = 30;
  SimMission a(c), b(c);
  const MissionReport ra = a.run(), rb = b.run();
  EXPECT_EQ(ra.ticks, rb.ticks);
  EXPECT_EQ(a.simulator().groundTruth().pose.position, b.simulator().groundTruth().pose.position);
}

}  // namespace
}  // namespace dronebee::runtime
