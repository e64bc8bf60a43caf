// Whole missions flown in the simulator with fixed seeds: the nominal harvest and the failure
// cases of the mission issue. Each asserts on the outcome the vehicle and the fruit end up in.
#include <algorithm>

#include <gtest/gtest.h>

#include "runtime/mission_core.hpp"
#include "runtime/sim/sim_mission.hpp"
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
bool onTheGround(SimMission& m) {
  return m.simulator().groundTruth().pose.position.z() < 0.45;
}

// When leaf `id` first runs in the mission of `c` (same seed, same mission: a failure can then be
// injected at a moment of that leaf instead of at a hand-picked time that drifts with tuning).
double firstRunOf(const MissionConfig& c, const std::string& id) {
  SimMission probe(c);
  const std::string suffix = "/" + id;
  for (int i = 0; i < 100 * 120; ++i) {
    probe.step();
    const std::string& leaf = probe.core().events().activeLeaf();
    if (leaf.size() >= suffix.size() && leaf.compare(leaf.size() - suffix.size(), suffix.size(), suffix) == 0)
      return bt::toSeconds(probe.simulator().now());
  }
  ADD_FAILURE() << id << " never ran";
  return -1;
}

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
  c.kill_switch_at_s = firstRunOf(c, "ReturnToHover") + 0.5;  // after the first delivery, not at a fixed time
  SimMission mission(c);
  const MissionReport r = mission.run();
  EXPECT_EQ(r.outcome, "FAILURE");
  EXPECT_EQ(mission.tree().rootBlackboard()->get<bool>("aborted"), true);
  EXPECT_TRUE(onTheGround(mission));
  EXPECT_LT(r.sim_time_s, 60.0);
}

TEST(SimMission, KillSwitchMidServoLandsAndDisarmsWithoutLettingGo) {
  MissionConfig c = baseConfig();
  c.kill_switch_at_s = firstRunOf(c, "VisualServo") + 1.0;  // the jaw on its way to the first apple
  SimMission mission(c);
  const MissionReport r = mission.run();
  EXPECT_EQ(r.outcome, "FAILURE");
  EXPECT_EQ(mission.tree().rootBlackboard()->get<bool>("aborted"), true);
  EXPECT_TRUE(onTheGround(mission));
  EXPECT_EQ(r.delivered, 0);
  EXPECT_EQ(r.dropped, 0);
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_FALSE(r.attempts[0].delivered);
}

TEST(SimMission, TargetLostDuringServoIsFollowedOnTheMapAndPicked) {
  // The camera link drops for 2 s in the middle of the first approach: the colour track is lost,
  // VisualServo goes on with the instance map's estimate, and the track is re-acquired after it.
  MissionConfig c = baseConfig();
  c.rgbd_outage_at_s = firstRunOf(c, "VisualServo") + 0.5;
  c.rgbd_outage_s = 2.0;
  SimMission mission(c);
  const MissionReport r = mission.run();
  EXPECT_EQ(r.outcome, "SUCCESS");
  ASSERT_GE(r.attempts.size(), 1u);
  EXPECT_TRUE(r.attempts[0].delivered) << r.attempts[0].failure;
  EXPECT_EQ(r.dropped, 0);
  EXPECT_TRUE(onTheGround(mission));
}

TEST(SimMission, GraspOnTrellisIsDetectedReleasedAndTheMissionGoesOn) {
  // SLAM drifts 6 cm along x late in the first approach (after the fruit was mapped): the jaw
  // overshoots the apple and the fingers close on the wood behind it. Retreat finds it out (the
  // pull does not move the vehicle), the jaw is opened, the apple retried or given up, and the
  // mission carries on to a landing with nothing dropped and nothing left in the jaw.
  MissionConfig c = baseConfig();
  c.pose_bias_at_s = firstRunOf(c, "VisualServo") + 2.0;
  c.pose_bias_x = -0.06;
  SimMission mission(c);
  const MissionReport r = mission.run();
  EXPECT_EQ(r.outcome, "SUCCESS");
  ASSERT_GE(r.attempts.size(), 1u);
  EXPECT_NE(r.attempts[0].failure.find("held fast"), std::string::npos) << r.attempts[0].failure;
  EXPECT_EQ(r.dropped, 0);
  EXPECT_EQ(mission.simulator().gripper().grasp, services::GraspKind::kNone);
  EXPECT_TRUE(onTheGround(mission));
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
  // SLAM lost at 15 s, hovering at the observation pose: the LocalizationHealthy guard gives it
  // its 1.5 s of grace (the estimate goes stale ~0.4 s after the last pose), meanwhile the
  // vehicle holds where it was on the IMU alone; then SafeLanding lands it blind and disarms.
  MissionConfig c = baseConfig();
  c.pose_outage_at_s = 15.0;
  RunOptions o;
  std::vector<MissionTelemetry> flight;  // truth and running leaf every 0.1 s
  o.on_telemetry = [&flight](const MissionTelemetry& t) { flight.push_back(t); };
  SimMission mission(c, o);
  const MissionReport r = mission.run();
  EXPECT_EQ(r.outcome, "FAILURE");
  EXPECT_EQ(mission.tree().rootBlackboard()->get<bool>("aborted"), true);

  auto landing = [](const MissionTelemetry& t) {
    const std::string suffix = "/safe_landing/Land";
    return t.active_leaf.size() >= suffix.size() &&
           t.active_leaf.compare(t.active_leaf.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  double land_start = -1, held_off = 0;
  Eigen::Vector3d at_loss = Eigen::Vector3d::Zero();
  for (const MissionTelemetry& t : flight) {
    if (t.sim_time_s <= c.pose_outage_at_s) at_loss = t.position_truth;
    if (t.sim_time_s <= c.pose_outage_at_s || land_start >= 0) continue;
    if (landing(t)) {
      land_start = t.sim_time_s;
    } else {
      held_off = std::max(held_off, (t.position_truth - at_loss).norm());
    }
  }
  // Hovered: landing began after the grace, and until then the vehicle stayed within 5 cm.
  ASSERT_GT(land_start, 0) << "SafeLanding's Land never ran";
  EXPECT_GE(land_start, c.pose_outage_at_s + 1.5);
  EXPECT_LT(land_start, c.pose_outage_at_s + 3.0);
  EXPECT_LT(held_off, 0.05);
  // Landed: Land's success (touch-down) after it began, the flight time ending there, the
  // airframe on its landing gear at rest below where it hovered, the motors stopped.
  const double touchdown = mission.core().events().touchDown();
  EXPECT_GT(touchdown, land_start);
  EXPECT_LE(touchdown, r.sim_time_s);
  EXPECT_NEAR(r.flight_time_s, touchdown - mission.core().events().takeOffStart(), 1e-9);
  const services::VehicleState& g = mission.simulator().groundTruth();
  EXPECT_TRUE(onTheGround(mission)) << g.pose.position.z();
  EXPECT_LT(g.velocity.norm(), 0.05);
  EXPECT_LT((g.pose.position - at_loss).head<2>().norm(), 0.10) << "came down where it hovered";
  EXPECT_EQ(mission.core().phase(), services::FlightPhase::kDisarmed);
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
