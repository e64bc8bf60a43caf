// An apple on a stick (visual-servoing experiments): the scripted motion, the apple following it
// without sway, and the RGB-D camera seeing it move.
#include <gtest/gtest.h>

#include <stdexcept>

#include "sim_test_util.hpp"

namespace dronebee::sim {
namespace {

TEST(StickMotion, SineHasItsAmplitudeAtAQuarterPeriodAndRestsOutsideItsCycles) {
  StickMotion m;
  m.amplitude = Eigen::Vector3d(0.1, 0.0, 0.05);
  m.period = 8.0;
  m.start = bt::fromSeconds(2.0);
  m.cycles = 2;
  EXPECT_EQ(m.offset(bt::fromSeconds(1.0)), Eigen::Vector3d::Zero());
  EXPECT_TRUE(m.offset(bt::fromSeconds(4.0)).isApprox(Eigen::Vector3d(0.1, 0.0, 0.05), 1e-12));
  EXPECT_TRUE(m.offset(bt::fromSeconds(8.0)).isApprox(Eigen::Vector3d(-0.1, 0.0, -0.05), 1e-12));
  EXPECT_EQ(m.offset(bt::fromSeconds(18.5)), Eigen::Vector3d::Zero());  // after two periods
  // Velocity: the derivative, largest at the start of a period.
  EXPECT_NEAR(m.velocity(bt::fromSeconds(2.0)).x(), 0.1 * 2 * M_PI / 8.0, 1e-12);
  EXPECT_NEAR(m.velocity(bt::fromSeconds(4.0)).x(), 0.0, 1e-12);
}

TEST(StickMotion, StepsAlternateBetweenPlusAndMinusTheAmplitude) {
  StickMotion m;
  m.shape = StickShape::kSteps;
  m.amplitude = Eigen::Vector3d(0.0, 0.08, 0.0);
  m.period = 4.0;
  EXPECT_DOUBLE_EQ(m.offset(bt::fromSeconds(1.0)).y(), 0.08);
  EXPECT_DOUBLE_EQ(m.offset(bt::fromSeconds(3.0)).y(), -0.08);
  EXPECT_DOUBLE_EQ(m.offset(bt::fromSeconds(5.0)).y(), 0.08);
  EXPECT_EQ(m.velocity(bt::fromSeconds(1.0)), Eigen::Vector3d::Zero());
}

TEST(SimStickApple, FollowsItsMotionWithoutSwayingInTheRotorWash) {
  SimulatorConfig cfg = testing::defaultConfig();
  cfg.start_height = 1.0;
  Simulator sim(cfg, 3);
  const std::size_t hanging = sim.apples().size();
  StickApple spec;
  spec.center = Eigen::Vector3d(1.0, 0.0, 1.0);  // 1 m ahead of a hovering vehicle: in its wash
  const int id = sim.addAppleOnStick(spec);
  ASSERT_EQ(static_cast<std::size_t>(id), hanging);
  ASSERT_EQ(sim.apples().size(), hanging + 1);
  services::VehicleState jig;
  jig.pose.position = Eigen::Vector3d(0.3, 0.0, 1.0);
  testing::run(sim, 1.0, &jig);
  EXPECT_EQ(sim.apples()[id].center, spec.center);  // rests: no sway in the wash
  EXPECT_EQ(sim.apples()[id].status, services::AppleStatus::kOnStem);

  StickMotion m;
  m.amplitude = Eigen::Vector3d(0.0, 0.1, 0.0);
  m.period = 4.0;
  m.start = sim.now();
  sim.setStickMotion(id, m);
  testing::run(sim, 1.0, &jig);  // a quarter period
  EXPECT_NEAR(sim.apples()[id].center.y(), 0.1, 1e-9);
  EXPECT_NEAR(sim.apples()[id].center.x(), 1.0, 1e-12);
  EXPECT_NEAR(sim.apples()[id].center.z(), 1.0, 1e-12);
}

TEST(SimStickApple, RejectsAnIdThatIsNotOnAStickAndABadSpec) {
  SimulatorConfig cfg = testing::defaultConfig();
  Simulator sim(cfg, 3);
  EXPECT_THROW(sim.setStickMotion(0, StickMotion{}), std::invalid_argument);  // hangs on a stem
  StickApple bad;
  bad.radius = 0.0;
  EXPECT_THROW(sim.addAppleOnStick(bad), std::invalid_argument);
}

// Pixel centroid of apple `id` in a frame's instance mask (label = id + 1).
Eigen::Vector2d maskCentroid(const sim::LabelledRgbdFrame& f, int id, int& pixels) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  pixels = 0;
  for (int v = 0; v < f.labels.height; ++v) {
    for (int u = 0; u < f.labels.width; ++u) {
      if (f.labels.instance_mask[static_cast<std::size_t>(v * f.labels.width + u)] != id + 1) continue;
      sum += Eigen::Vector2d(u, v);
      ++pixels;
    }
  }
  return pixels ? Eigen::Vector2d(sum / pixels) : sum;
}

TEST(SimStickApple, TheRgbdCameraSeesItMove) {
  SimulatorConfig cfg = testing::defaultConfig();
  cfg.enable_cameras = true;
  cfg.sensors.stereo.enabled = false;
  cfg.world.apples.count = 0;
  cfg.start_height = 1.0;
  Simulator sim(cfg, 5);
  StickApple spec;
  spec.center = Eigen::Vector3d(1.2, 0.0, 1.0);
  const int id = sim.addAppleOnStick(spec);
  services::VehicleState jig;
  jig.pose.position = Eigen::Vector3d(0.2, 0.0, 1.0);
  StickMotion m;
  m.amplitude = Eigen::Vector3d(0.0, 0.1, 0.0);  // to the left (+y)
  m.period = 4.0;
  m.start = bt::fromSeconds(0.5);
  sim.setStickMotion(id, m);
  testing::run(sim, 0.1, &jig);
  auto before = sim.takeRgbd();
  testing::run(sim, 1.4, &jig);  // to t = 1.5 s: a quarter period into the motion
  auto after = sim.takeRgbd();
  ASSERT_FALSE(before.empty());
  ASSERT_FALSE(after.empty());
  int n0 = 0, n1 = 0;
  const Eigen::Vector2d c0 = maskCentroid(before.back(), id, n0);
  const Eigen::Vector2d c1 = maskCentroid(after.back(), id, n1);
  ASSERT_GT(n0, 50);
  ASSERT_GT(n1, 50);
  // Camera x is to the right: an apple moving left moves to smaller u, by about f * 0.1 / 1.0.
  const double fx = cfg.sensors.rgbd.color.intrinsics.fx;
  EXPECT_LT(c1.x() - c0.x(), -0.5 * fx * 0.1 / 1.0);
  EXPECT_NEAR(c1.y(), c0.y(), 3.0);
}

}  // namespace
}  // namespace dronebee::sim
