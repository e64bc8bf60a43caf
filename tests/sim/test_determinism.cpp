// Same seed, same output; another seed, other noise.
#include <gtest/gtest.h>

#include "sim_test_util.hpp"

namespace dronebee::sim {
namespace {

struct Trace {
  std::vector<services::ImuSample> imu;
  std::vector<services::PoseStamped> poses;
  services::VehicleState final_state;
};

Trace fly(std::uint64_t seed) {
  SimulatorConfig c = testing::defaultConfig();
  c.world.turbulence.enabled = true;
  c.start_height = 1.2;
  Simulator sim(c, seed);
  Trace t;
  for (int k = 0; k < 300; ++k) {  // 3 s at a 100 Hz controller rate
    services::AttitudeCommand cmd;
    cmd.roll = 0.05 * std::sin(0.02 * k);
    cmd.pitch = 0.05 * std::cos(0.03 * k);
    cmd.thrust_percent = sim.hoverThrustPercent() + (k % 50 < 25 ? 2.0 : -2.0);
    sim.setCommand(cmd);
    if (k == 100) sim.closeGripper();
    sim.step(bt::fromMillis(10));
    for (auto& s : sim.takeImu()) t.imu.push_back(s);
    for (auto& p : sim.takePoses()) t.poses.push_back(p);
  }
  t.final_state = sim.groundTruth();
  return t;
}

TEST(SimDeterminism, SameSeedGivesIdenticalOutput) {
  const Trace a = fly(99), b = fly(99);
  ASSERT_EQ(a.imu.size(), b.imu.size());
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.imu.size(); ++i) {
    ASSERT_EQ(a.imu[i].stamp, b.imu[i].stamp);
    ASSERT_EQ(a.imu[i].accel, b.imu[i].accel);  // bitwise equal
    ASSERT_EQ(a.imu[i].gyro, b.imu[i].gyro);
  }
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    ASSERT_EQ(a.poses[i].stamp, b.poses[i].stamp);
    ASSERT_EQ(a.poses[i].pose.position, b.poses[i].pose.position);
  }
  EXPECT_EQ(a.final_state.pose.position, b.final_state.pose.position);
}

TEST(SimDeterminism, OtherSeedGivesOtherNoise) {
  const Trace a = fly(1), b = fly(2);
  ASSERT_EQ(a.imu.size(), b.imu.size());
  EXPECT_NE(a.imu[10].accel, b.imu[10].accel);
}

}  // namespace
}  // namespace dronebee::sim
