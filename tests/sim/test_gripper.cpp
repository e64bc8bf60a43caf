// Gripper and fruit: full, partial and trellis grasps, detach by a backward pull, the payload's
// pitch kick, release at the delivery spot, and sway in the rotor wash.
#include <cmath>

#include <gtest/gtest.h>

#include "sim_test_util.hpp"

namespace dronebee::sim {
namespace {

using services::AppleStatus;
using services::GraspKind;
using testing::defaultConfig;
using testing::run;

/// A vehicle held level in a jig with its jaw centre at `jaw` (world).
services::VehicleState jigAt(const Simulator& sim, const Eigen::Vector3d& jaw) {
  services::VehicleState s;
  s.pose.position = jaw - sim.config().vehicle.jaw.jaw_center;
  return s;
}

class SimGripper : public ::testing::Test {
 protected:
  SimGripper() : sim_(makeConfig(), 21) {}
  static SimulatorConfig makeConfig() {
    SimulatorConfig c = defaultConfig();
    c.start_height = 1.0;
    return c;
  }
  services::AppleTruth apple0() const { return sim_.apples().at(0); }
  Simulator sim_;
};

TEST_F(SimGripper, ClosingOnACentredAppleGripsItFully) {
  services::VehicleState jig = jigAt(sim_, apple0().center);
  sim_.closeGripper();
  run(sim_, 3.0, &jig);
  EXPECT_EQ(sim_.gripper().grasp, GraspKind::kFull);
  EXPECT_EQ(sim_.gripper().apple_id, 0);
  EXPECT_EQ(sim_.apples()[0].status, AppleStatus::kGripped);
  // The stroke stalls on the apple, short of fully closed.
  EXPECT_LT(sim_.gripper().stroke, sim_.config().vehicle.jaw.stroke_max - 0.01);
  EXPECT_NEAR(sim_.gripper().jaw_radius, apple0().radius, 0.002);
  EXPECT_NEAR(sim_.massProperties().mass, 3.4 + apple0().mass, 1e-9);
}

TEST_F(SimGripper, BackwardPullDetachesTheAppleAndOpeningOverTheBasketDeliversIt) {
  const services::AppleTruth a = apple0();
  services::VehicleState jig = jigAt(sim_, a.center);
  sim_.closeGripper();
  run(sim_, 3.0, &jig);
  ASSERT_EQ(sim_.apples()[0].status, AppleStatus::kGripped);
  // Back away at 10 cm/s: the stem stretches (200 N/m) until its pull passes 8 N.
  double detached_at = -1;
  for (int i = 0; i < 1000 && detached_at < 0; ++i) {
    jig.pose.position.x() -= 1e-4;
    run(sim_, 0.001, &jig);
    if (sim_.apples()[0].status == AppleStatus::kHarvested) detached_at = a.center.x() - sim_.apples()[0].center.x();
  }
  ASSERT_GT(detached_at, 0);
  // |m g z - k d| > 8 N at d ~ sqrt(8^2 - (m g)^2) / k.
  const double w = a.mass * 9.80665;
  EXPECT_NEAR(detached_at, std::sqrt(64.0 - w * w) / 200.0, 0.004);
  EXPECT_NEAR(sim_.massProperties().mass, 3.4 + a.mass, 1e-9);
  // The payload kicks the pitch: out of the jig, the nose drops (positive pitch rate in FLU).
  services::AttitudeCommand cmd;
  cmd.thrust_percent = sim_.hoverThrustPercent();
  sim_.setCommand(cmd);
  run(sim_, 0.05);
  EXPECT_GT(sim_.groundTruth().angular_velocity.y(), 0.02);
  // Fly (teleport) to the basket and open.
  services::VehicleState over = jigAt(sim_, sim_.config().world.delivery + Eigen::Vector3d(0, 0, 0.8));
  sim_.openGripper();
  run(sim_, 3.0, &over);
  EXPECT_EQ(sim_.apples()[0].status, AppleStatus::kDelivered);
  EXPECT_EQ(sim_.gripper().grasp, GraspKind::kNone);
  EXPECT_NEAR(sim_.massProperties().mass, 3.4, 1e-9);
}

TEST_F(SimGripper, AppleOutsideTheCavityIsHeldPartially) {
  services::VehicleState jig = jigAt(sim_, apple0().center + Eigen::Vector3d(0, 0.045, 0));
  sim_.closeGripper();
  run(sim_, 3.0, &jig);
  EXPECT_EQ(sim_.gripper().grasp, GraspKind::kPartial);
  EXPECT_EQ(sim_.apples()[0].status, AppleStatus::kGripped);
}

TEST_F(SimGripper, ClosingOnTrellisWoodTethersTheVehicle) {
  const WorldParams& w = sim_.config().world;
  // Low on the trellis, below the harvesting region: the bottom frame lath at z = trellis_bottom.
  services::VehicleState jig = jigAt(sim_, Eigen::Vector3d(w.rig.front_x - 0.01, -0.5, w.rig.trellis_bottom));
  sim_.closeGripper();
  run(sim_, 3.0, &jig);
  EXPECT_EQ(sim_.gripper().grasp, GraspKind::kTrellis);
  EXPECT_EQ(sim_.gripper().apple_id, -1);
  // Out of the jig, flying away is resisted by the tether.
  services::AttitudeCommand cmd;
  cmd.thrust_percent = sim_.hoverThrustPercent();
  cmd.pitch = -0.3;  // nose up: accelerate backwards
  sim_.setCommand(cmd);
  run(sim_, 2.0);
  EXPECT_LT((sim_.gripper().jaw_center - Eigen::Vector3d(w.rig.front_x - 0.01, -0.5, w.rig.trellis_bottom)).norm(),
            0.1);
  // Opening lets go.
  sim_.openGripper();
  run(sim_, 0.5);
  EXPECT_EQ(sim_.gripper().grasp, GraspKind::kNone);
}

TEST_F(SimGripper, EmptyJawClosesFully) {
  services::VehicleState jig = jigAt(sim_, Eigen::Vector3d(0.5, 0.0, 1.0));
  sim_.closeGripper();
  run(sim_, 3.0, &jig);
  EXPECT_EQ(sim_.gripper().grasp, GraspKind::kNone);
  EXPECT_NEAR(sim_.gripper().stroke, 0.10, 1e-9);
}

TEST_F(SimGripper, FruitSwaysInTheRotorWashAndSettles) {
  const services::AppleTruth a = apple0();
  // Hover 40 cm in front of the apple.
  services::VehicleState jig;
  jig.pose.position = a.center - Eigen::Vector3d(0.4, 0, 0);
  services::AttitudeCommand cmd;
  cmd.thrust_percent = sim_.hoverThrustPercent();
  sim_.setCommand(cmd);
  double max_offset = 0;
  for (int i = 0; i < 3000; ++i) {
    run(sim_, 0.001, &jig);
    max_offset = std::max(max_offset, (sim_.apples()[0].center - a.center).norm());
  }
  EXPECT_GT(max_offset, 1e-4);  // it moves...
  EXPECT_LT(max_offset, 0.02);  // ...a little
}

}  // namespace
}  // namespace dronebee::sim
