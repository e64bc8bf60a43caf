// VisualServo: the per-axis setpoint that brings the JAW (0.84 m ahead) to the apple, success when
// within tolerance and stable, the map fallback, target gone, timeout and halt.
#include <vector>

#include "actions/visual_servo.hpp"
#include "tests/actions/servo_leaf_test.hpp"

namespace dronebee::testing {
namespace {

using services::AxisMode;
using services::FlightCommandResult;
using services::TargetSource;
using ::testing::HasSubstr;

using VisualServoTest = ServoLeafTest;

TEST_F(VisualServoTest, FliesVelocityInXAndPositionInYZThatAlignTheJaw) {
  // Vehicle at the origin facing +x; the jaw is at (0.84, 0, 0.95); the apple 0.5 m further on,
  // 0.1 m to the left and 0.05 m up.
  const Eigen::Vector3d apple(1.34, 0.10, 1.00);
  ON_CALL(perception, target()).WillByDefault(Return(appleAt(apple)));
  build("<VisualServo target=\"4\" approach_speed=\"0.2\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(last.x.mode, AxisMode::kVelocity);
  EXPECT_DOUBLE_EQ(last.x.velocity, 0.2);  // far: capped at approach_speed
  EXPECT_EQ(last.y.mode, AxisMode::kPosition);
  EXPECT_NEAR(last.y.position, 0.10, 1e-12);
  EXPECT_EQ(last.z.mode, AxisMode::kPosition);
  EXPECT_NEAR(last.z.position, 1.00 - geometry.jaw_center_body.z(), 1e-12);
  EXPECT_EQ(last.yaw.mode, AxisMode::kPosition);
  EXPECT_NEAR(last.yaw.position, 0.0, 1e-12);
}

TEST_F(VisualServoTest, WithAZGainItClimbsInVelocityModeProportionallyCapped) {
  // The jaw 3 cm below the apple: 3 /s x 0.03 m = 0.09 m/s up; 0.5 m below: capped at 0.2 m/s.
  const double jaw_z = 1.0 + geometry.jaw_center_body.z();
  ON_CALL(perception, target()).WillByDefault(Return(appleAt({1.34, 0.0, jaw_z + 0.03})));
  build("<VisualServo target=\"4\" approach_speed=\"0.2\" z_gain=\"3.0\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(last.z.mode, AxisMode::kVelocity);
  EXPECT_NEAR(last.z.velocity, 0.09, 1e-9);
  EXPECT_EQ(last.y.mode, AxisMode::kPosition);  // y still holds
  ON_CALL(perception, target()).WillByDefault(Return(appleAt({1.34, 0.0, jaw_z - 0.5})));
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_NEAR(last.z.velocity, -0.2, 1e-9);
}

TEST_F(VisualServoTest, SlowsDownNearTheGoalAndHonoursTheStandoff) {
  const Eigen::Vector3d jaw = geometry.jawInWorld({0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity());
  ON_CALL(perception, target()).WillByDefault(Return(appleAt(jaw + Eigen::Vector3d(0.15, 0, 0))));
  build("<VisualServo target=\"4\" standoff=\"0.10\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_NEAR(last.x.velocity, 0.05 * actions::VisualServo::kApproachGain, 1e-12);
}

TEST_F(VisualServoTest, TipClearanceStopsShortOfASmallApplesFarSideOnly) {
  // finger_reach 0.04 + tip_clearance 0.005 - radius: a 3 cm apple gets a 1.5 cm standoff, a 5 cm
  // one none (its far side is beyond the fingertips anyway).
  const Eigen::Vector3d jaw = geometry.jawInWorld({0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity());
  services::TargetEstimate small = appleAt(jaw + Eigen::Vector3d(0.10, 0, 0));
  small.radius = 0.03;
  services::TargetEstimate big = small;
  big.radius = 0.05;
  EXPECT_CALL(perception, target()).WillOnce(Return(small)).WillOnce(Return(big));
  build("<VisualServo target=\"4\" tip_clearance=\"0.005\" gain=\"1.0\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_NEAR(last.x.velocity, 0.10 - 0.015, 1e-12);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_NEAR(last.x.velocity, 0.10, 1e-12);
}

TEST_F(VisualServoTest, TipClearanceStandoffIsCappedSoTheAppleStaysInTheFingers) {
  const Eigen::Vector3d jaw = geometry.jawInWorld({0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity());
  services::TargetEstimate tiny = appleAt(jaw + Eigen::Vector3d(0.10, 0, 0));
  tiny.radius = 0.005;  // a badly occluded apple's radius estimate
  ON_CALL(perception, target()).WillByDefault(Return(tiny));
  build("<VisualServo target=\"4\" tip_clearance=\"0.005\" max_standoff=\"0.025\" gain=\"1.0\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_NEAR(last.x.velocity, 0.10 - 0.025, 1e-12);
}

TEST_F(VisualServoTest, FeedsTheSlowDownForwardInsideTheSlowDownZoneOnly) {
  const Eigen::Vector3d jaw = geometry.jawInWorld({0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity());
  EXPECT_CALL(perception, target())
      .WillOnce(Return(appleAt(jaw + Eigen::Vector3d(0.60, 0, 0))))
      .WillOnce(Return(appleAt(jaw + Eigen::Vector3d(0.10, 0, 0))));
  services::LocalizationEstimate moving = estimateAt({0.0, 0.0, 1.0});
  moving.state.velocity = Eigen::Vector3d(0.2, 0, 0);  // on the profile
  ON_CALL(localization, estimate()).WillByDefault(Return(moving));
  build("<VisualServo target=\"4\" approach_speed=\"0.5\" gain=\"2.0\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_DOUBLE_EQ(last.x.velocity, 0.5);  // cruising: capped, no feed-forward
  EXPECT_DOUBLE_EQ(last.x.acceleration, 0.0);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_NEAR(last.x.velocity, 0.2, 1e-12);       // gain x error
  EXPECT_NEAR(last.x.acceleration, -0.4, 1e-12);  // d/dt (gain x error) = -gain x speed
}

TEST_F(VisualServoTest, TheSlowDownFeedForwardUsesTheSpeedTheVehicleHas) {
  // At rest 10 cm short of the goal (after the approach line): no braking, only the pull of
  // gain x error; moving at 0.05 m/s, braking for 0.05 m/s; faster than the profile, its speed.
  const Eigen::Vector3d jaw = geometry.jawInWorld({0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity());
  ON_CALL(perception, target()).WillByDefault(Return(appleAt(jaw + Eigen::Vector3d(0.10, 0, 0))));
  services::LocalizationEstimate e = estimateAt({0.0, 0.0, 1.0});
  EXPECT_CALL(localization, estimate()).WillRepeatedly([&] { return e; });
  build("<VisualServo target=\"4\" approach_speed=\"0.5\" gain=\"2.0\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_NEAR(last.x.velocity, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(last.x.acceleration, 0.0);
  e.state.velocity.x() = 0.05;
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_NEAR(last.x.acceleration, -0.1, 1e-12);
  e.state.velocity.x() = 0.6;
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_NEAR(last.x.acceleration, -0.4, 1e-12);  // clamped to the commanded 0.2 m/s
}

TEST_F(VisualServoTest, FarAwayItFliesALineToThePreGraspPointFirst) {
  // Jaw at (0.84, 0, 0.95); apple 0.6 m ahead, 0.3 m left: the line ends with the jaw 6 cm
  // short of the apple along the heading, then the servo takes over.
  const Eigen::Vector3d apple(1.44, 0.30, 1.10);
  ON_CALL(perception, target()).WillByDefault(Return(appleAt(apple)));
  const Eigen::Vector3d airframe_goal = apple - geometry.jaw_center_body;
  const Eigen::Vector3d pregrasp = airframe_goal - Eigen::Vector3d(0.06, 0, 0);
  Eigen::Vector3d sent = Eigen::Vector3d::Zero();
  EXPECT_CALL(flight, goTo(_, 0.0))
      .WillOnce(::testing::DoAll(::testing::SaveArg<0>(&sent), Return(FlightCommandResult::ok())));
  EXPECT_CALL(flight, setSetpoint(_)).Times(0);
  build("<VisualServo target=\"4\" approach_distance=\"0.06\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_TRUE(sent.isApprox(pregrasp, 1e-12)) << sent.transpose();
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);  // same estimate: no new line
  ::testing::Mock::VerifyAndClearExpectations(&flight);

  // The vehicle arrives within `handover` (4 cm) of the line's end: the servo flies from here.
  ON_CALL(flight, setSetpoint(_))
      .WillByDefault(::testing::DoAll(::testing::SaveArg<0>(&last), Return(FlightCommandResult::ok())));
  EXPECT_CALL(flight, goTo(_, _)).Times(0);
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt(pregrasp + Eigen::Vector3d(-0.03, 0, 0))));
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(last.x.mode, AxisMode::kVelocity);
  EXPECT_NEAR(last.y.position, airframe_goal.y(), 1e-12);
}

TEST_F(VisualServoTest, TheServoTakesOverOnlyOnceTheVehicleIsSlow) {
  // At the line's end but still moving at 0.3 m/s (the vehicle lags its line): the controller's
  // bumpless switch would carry that speed into the servo, so the line keeps flying.
  const Eigen::Vector3d apple(1.44, 0.30, 1.10);
  ON_CALL(perception, target()).WillByDefault(Return(appleAt(apple)));
  const Eigen::Vector3d pregrasp = apple - geometry.jaw_center_body;  // approach_distance 0
  ON_CALL(flight, goTo(_, _)).WillByDefault(Return(FlightCommandResult::ok()));
  services::LocalizationEstimate e = estimateAt({0.0, 0.0, 1.0});
  EXPECT_CALL(localization, estimate()).WillRepeatedly([&] { return e; });
  build("<VisualServo target=\"4\" approach_distance=\"0.0\" handover_speed=\"0.15\"/>");
  EXPECT_CALL(flight, setSetpoint(_)).Times(0);
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  e = estimateAt(pregrasp + Eigen::Vector3d(-0.01, 0, 0));
  e.state.velocity = Eigen::Vector3d(0.3, 0, 0);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  ::testing::Mock::VerifyAndClearExpectations(&flight);
  e.state.velocity = Eigen::Vector3d(0.1, 0, 0);
  EXPECT_CALL(flight, setSetpoint(_))
      .WillOnce(::testing::DoAll(::testing::SaveArg<0>(&last), Return(FlightCommandResult::ok())));
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(last.x.mode, AxisMode::kVelocity);
}

TEST_F(VisualServoTest, TheApproachLineIsReplannedWhenTheTargetMoves) {
  Eigen::Vector3d apple(1.44, 0.30, 1.10);
  EXPECT_CALL(perception, target()).WillRepeatedly([&] { return appleAt(apple); });
  std::vector<Eigen::Vector3d> lines;
  EXPECT_CALL(flight, goTo(_, _)).WillRepeatedly([&](const Eigen::Vector3d& p, double) {
    lines.push_back(p);
    return FlightCommandResult::ok();
  });
  build("<VisualServo target=\"4\" approach_distance=\"0.06\" replan_distance=\"0.03\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  apple.y() += 0.02;  // within replan_distance of the planned line's end
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(lines.size(), 1u);
  apple.y() += 0.02;  // now 4 cm off
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NEAR(lines[1].y(), 0.34, 1e-12);
}

TEST_F(VisualServoTest, AlreadyCloseItServosAtOnce) {
  // A retry starts with the jaw 5 cm short of the apple: no line, the servo finishes.
  const Eigen::Vector3d jaw = geometry.jawInWorld({0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity());
  ON_CALL(perception, target()).WillByDefault(Return(appleAt(jaw + Eigen::Vector3d(0.05, 0.01, 0))));
  EXPECT_CALL(flight, goTo(_, _)).Times(0);
  build("<VisualServo target=\"4\" approach_distance=\"0.06\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(last.x.mode, AxisMode::kVelocity);
}

TEST_F(VisualServoTest, ARefusedApproachLineFailsAndHolds) {
  ON_CALL(perception, target()).WillByDefault(Return(appleAt({1.44, 0.30, 1.10})));
  EXPECT_CALL(flight, goTo(_, _)).WillOnce(Return(FlightCommandResult::refused("not flying")));
  EXPECT_CALL(flight, holdPosition()).Times(::testing::AtLeast(1));
  build("<VisualServo target=\"4\" approach_distance=\"0.06\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
}

TEST_F(VisualServoTest, SucceedsWhenTheJawStaysWithinToleranceForTheStableTimeThenHolds) {
  const Eigen::Vector3d jaw = geometry.jawInWorld({0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity());
  ON_CALL(perception, target()).WillByDefault(Return(appleAt(jaw + Eigen::Vector3d(0.01, -0.01, 0.015))));
  build("<VisualServo target=\"4\" tolerance=\"0.02\" stable_time=\"0.3\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.2), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(perception, stopTracking()).Times(1);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::SUCCESS);
}

TEST_F(VisualServoTest, LeavingTheToleranceRestartsTheStableTime) {
  const Eigen::Vector3d jaw = geometry.jawInWorld({0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity());
  EXPECT_CALL(perception, target())
      .WillOnce(Return(appleAt(jaw)))
      .WillOnce(Return(appleAt(jaw + Eigen::Vector3d(0, 0.05, 0))))  // a gust
      .WillRepeatedly(Return(appleAt(jaw)));
  build("<VisualServo target=\"4\" stable_time=\"0.3\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.2), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.2), NodeStatus::RUNNING);  // within again from here
  EXPECT_EQ(tickAfter(0.2), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::SUCCESS);
}

TEST_F(VisualServoTest, KeepsServoingOnTheMapEstimateWhileTheTrackIsLost) {
  ON_CALL(perception, target()).WillByDefault(Return(appleAt({1.5, 0.0, 1.0}, -1, TargetSource::kMap)));
  build("<VisualServo target=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_GT(last.x.velocity, 0.0);
}

TEST_F(VisualServoTest, FailsAndHoldsWhenTheTargetIsGone) {
  EXPECT_CALL(perception, target())
      .WillOnce(Return(appleAt({1.5, 0.0, 1.0})))
      .WillOnce(Return(services::TargetEstimate{}));
  build("<VisualServo target=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(perception, stopTracking()).Times(1);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("VisualServo"), HasSubstr("lost"));
}

TEST_F(VisualServoTest, FailsWhenPerceptionCannotTrackTheId) {
  EXPECT_CALL(perception, track(5)).WillOnce(Return(false));
  EXPECT_CALL(flight, setSetpoint(_)).Times(0);
  build("<VisualServo target=\"5\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
}

TEST_F(VisualServoTest, TimesOutAndHolds) {
  ON_CALL(perception, target()).WillByDefault(Return(appleAt({1.5, 0.0, 1.0})));
  build("<VisualServo target=\"4\" timeout=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(3.9), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(perception, stopTracking()).Times(1);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::FAILURE);
}

TEST_F(VisualServoTest, HaltedHoldsAndStopsTracking) {
  ON_CALL(perception, target()).WillByDefault(Return(appleAt({1.5, 0.0, 1.0})));
  build("<VisualServo target=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(perception, stopTracking()).Times(1);
  tree.haltTree();
}

TEST_F(VisualServoTest, FailsAndHoldsWhenTheSetpointIsRefused) {
  ON_CALL(perception, target()).WillByDefault(Return(appleAt({1.5, 0.0, 1.0})));
  EXPECT_CALL(flight, setSetpoint(_)).WillOnce(Return(FlightCommandResult::refused("not flying")));
  EXPECT_CALL(flight, holdPosition()).Times(1);
  build("<VisualServo target=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
}

}  // namespace
}  // namespace dronebee::testing
