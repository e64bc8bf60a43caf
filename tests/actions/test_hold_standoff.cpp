// HoldStandoff: the per-axis position setpoint that keeps the JAW (0.84 m ahead) `standoff`
// before a moving apple, the apple's velocity fed forward, success after the duration, the apple
// unseen for too long, the target gone, timeout and halt.
#include "actions/hold_standoff.hpp"
#include "tests/actions/servo_leaf_test.hpp"

namespace dronebee::testing {
namespace {

using services::AxisMode;
using services::FlightCommandResult;
using services::TargetSource;
using ::testing::HasSubstr;

class HoldStandoffTest : public ServoLeafTest {
 protected:
  /// An apple resting at `p`, seen in the frame of this very tick.
  void restingAt(const Eigen::Vector3d& p) {
    ON_CALL(perception, target()).WillByDefault(::testing::Invoke([this, p] { return appleAt(p, clock->now()); }));
  }
};

TEST_F(HoldStandoffTest, HoldsTheJawTheStandoffBeforeTheAppleOnEveryAxisInPositionMode) {
  // Vehicle at (0, 0, 1) facing +x; apple 1.2 m ahead, 0.1 m left, 0.05 m up.
  const Eigen::Vector3d apple(1.2, 0.10, 1.05);
  ON_CALL(perception, target()).WillByDefault(Return(appleAt(apple, clock->now())));
  build("<HoldStandoff target=\"4\" standoff=\"0.20\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  for (const auto* axis : {&last.x, &last.y, &last.z, &last.yaw}) EXPECT_EQ(axis->mode, AxisMode::kPosition);
  // The jaw (0.84 m ahead, 0.05 m low) lands 0.20 m short of the apple along +x.
  EXPECT_NEAR(last.x.position, 1.2 - 0.20 - geometry.jaw_center_body.x(), 1e-12);
  EXPECT_NEAR(last.y.position, 0.10, 1e-12);
  EXPECT_NEAR(last.z.position, 1.05 - geometry.jaw_center_body.z(), 1e-12);
  EXPECT_NEAR(last.yaw.position, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(last.x.velocity, 0.0);  // one sighting: no velocity yet
}

TEST_F(HoldStandoffTest, TheStandoffIsAlongTheStartingHeading) {
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0.0, 0.0, 1.0}, M_PI / 2)));
  const Eigen::Vector3d apple(0.0, 1.2, 1.0);
  ON_CALL(perception, target()).WillByDefault(Return(appleAt(apple, clock->now())));
  build("<HoldStandoff target=\"4\" standoff=\"0.30\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_NEAR(last.x.position, 0.0, 1e-12);
  EXPECT_NEAR(last.y.position, 1.2 - 0.30 - geometry.jaw_center_body.x(), 1e-12);
  EXPECT_NEAR(last.yaw.position, M_PI / 2, 1e-12);
}

TEST_F(HoldStandoffTest, HoldsTheJawBelowTheAppleWhenAsked) {
  ON_CALL(perception, target()).WillByDefault(Return(appleAt({1.2, 0.0, 1.05}, clock->now())));
  build("<HoldStandoff target=\"4\" below=\"0.06\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_NEAR(last.z.position, 1.05 - 0.06 - geometry.jaw_center_body.z(), 1e-12);
  EXPECT_NEAR(last.x.position, 1.2 - 0.20 - geometry.jaw_center_body.x(), 1e-12);
}

TEST_F(HoldStandoffTest, FeedsTheApplesVelocityForwardAndLeadsTheEstimateOverItsAge) {
  // The apple moves at 0.1 m/s in +y; each sighting is 20 ms old when the leaf reads it.
  auto sighting = [&] {
    const double t = bt::toSeconds(clock->now());
    return appleAt(Eigen::Vector3d(1.2, 0.1 * (t - 0.02), 1.0), clock->now() - bt::fromMillis(20));
  };
  ON_CALL(perception, target()).WillByDefault(::testing::Invoke(sighting));
  clock->advance(bt::fromSeconds(1.0));
  build("<HoldStandoff target=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  for (int k = 0; k < 150; ++k) EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);  // 3 s: filter settled
  EXPECT_NEAR(last.y.velocity, 0.1, 1e-3);
  EXPECT_NEAR(last.x.velocity, 0.0, 1e-9);
  const double t = bt::toSeconds(clock->now());
  EXPECT_NEAR(last.y.position, 0.1 * t, 2e-4);  // where the apple is now, not 20 ms ago
}

TEST_F(HoldStandoffTest, LeadExtrapolatesFurtherAlongTheApplesVelocity) {
  auto sighting = [&] {
    const double t = bt::toSeconds(clock->now());
    return appleAt(Eigen::Vector3d(1.2, 0.1 * t, 1.0), clock->now());
  };
  ON_CALL(perception, target()).WillByDefault(::testing::Invoke(sighting));
  build("<HoldStandoff target=\"4\" lead=\"0.4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  for (int k = 0; k < 150; ++k) EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_NEAR(last.y.position, 0.1 * (bt::toSeconds(clock->now()) + 0.4), 5e-4);
}

TEST_F(HoldStandoffTest, SucceedsAfterTheDurationThenHoldsAndStopsTracking) {
  restingAt({1.2, 0.0, 1.0});
  build("<HoldStandoff target=\"4\" duration=\"2\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(1.9), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(perception, stopTracking()).Times(1);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::SUCCESS);
}

TEST_F(HoldStandoffTest, KeepsFollowingTheMapEstimateWhileMappingStillSeesTheApple) {
  // The colour track is lost, but the map goes on fusing detections: its stamp advances.
  auto sighting = [&] {
    const double t = bt::toSeconds(clock->now());
    return appleAt(Eigen::Vector3d(1.2, 0.1 * t, 1.0), clock->now(), TargetSource::kMap);
  };
  ON_CALL(perception, target()).WillByDefault(::testing::Invoke(sighting));
  build("<HoldStandoff target=\"4\" max_lost=\"0.5\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_NEAR(last.y.velocity, 0.1, 1e-3);
}

TEST_F(HoldStandoffTest, AnEstimateThatStopsAdvancingCoastsAtItsLastVelocityThenFails) {
  EXPECT_CALL(perception, target())
      .WillOnce(Return(appleAt({1.2, 0.0, 1.0}, 0)))
      .WillOnce(Return(appleAt({1.2, 0.01, 1.0}, bt::fromMillis(100))))
      .WillRepeatedly(Return(appleAt({1.2, 0.01, 1.0}, bt::fromMillis(100), TargetSource::kMap)));
  build("<HoldStandoff target=\"4\" max_lost=\"1.0\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::RUNNING);
  EXPECT_GT(last.y.velocity, 0.0);
  const double v = last.y.velocity;
  EXPECT_EQ(tickAfter(0.6), NodeStatus::RUNNING);  // 0.6 s unseen: coasts
  EXPECT_DOUBLE_EQ(last.y.velocity, v);
  EXPECT_NEAR(last.y.position, 0.01 + v * 0.6, 1e-12);
  EXPECT_EQ(tickAfter(0.4), NodeStatus::RUNNING);  // 1.0 s unseen: still within max_lost
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(perception, stopTracking()).Times(1);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("HoldStandoff"), HasSubstr("not seen for more than 1 s"));
}

TEST_F(HoldStandoffTest, FollowsAFreshInstanceWhenTheMapLeavesTheMovingAppleBehind) {
  // Instance 4 stopped being updated at t = 0; instance 7, seen just now, is 5 cm further on.
  bool on_seven = false;
  ON_CALL(perception, target()).WillByDefault(::testing::Invoke([&] {
    return on_seven ? appleAt({1.2, 0.05, 1.0}, clock->now()) : appleAt({1.2, 0.0, 1.0}, 0);
  }));
  services::FruitInstance seven;
  seven.id = 7;
  seven.position = Eigen::Vector3d(1.2, 0.05, 1.0);
  seven.confirmed = true;
  ON_CALL(fruit_map, instances(_)).WillByDefault(::testing::Invoke([&](bool) {
    seven.last_seen = clock->now();
    return std::vector<services::FruitInstance>{seven};
  }));
  EXPECT_CALL(perception, track(4)).WillOnce(Return(true));
  EXPECT_CALL(perception, track(7)).WillOnce(::testing::DoAll(::testing::Assign(&on_seven, true), Return(true)));
  build("<HoldStandoff target=\"4\" tracked=\"{followed}\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("followed"), 4);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::RUNNING);  // 0.1 s old: still instance 4
  EXPECT_NEAR(last.y.position, 0.0, 1e-12);
  EXPECT_EQ(tickAfter(0.2), NodeStatus::RUNNING);  // 0.3 s old: instance 7 takes over
  EXPECT_NEAR(last.y.position, 0.05, 1e-12);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("followed"), 7);
}

TEST_F(HoldStandoffTest, FollowsAFreshInstanceWhenItsOwnIsGoneFromTheMap) {
  bool on_seven = false;
  EXPECT_CALL(perception, target())
      .WillOnce(Return(appleAt({1.2, 0.0, 1.0}, 0)))
      .WillOnce(Return(services::TargetEstimate{}))  // merged away
      .WillRepeatedly(::testing::Invoke([&] {
        return appleAt({1.2, 0.02, 1.0}, clock->now());
      }));
  services::FruitInstance seven;
  seven.id = 7;
  seven.position = Eigen::Vector3d(1.2, 0.02, 1.0);
  seven.confirmed = true;
  ON_CALL(fruit_map, instances(_)).WillByDefault(::testing::Invoke([&](bool) {
    seven.last_seen = clock->now();
    return std::vector<services::FruitInstance>{seven};
  }));
  EXPECT_CALL(perception, track(4)).WillOnce(Return(true));
  EXPECT_CALL(perception, track(7)).WillOnce(::testing::DoAll(::testing::Assign(&on_seven, true), Return(true)));
  build("<HoldStandoff target=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_TRUE(on_seven);
  EXPECT_NEAR(last.y.position, 0.02, 1e-12);
}

TEST_F(HoldStandoffTest, DoesNotJumpToAnAppleFarFromThePrediction) {
  ON_CALL(perception, target()).WillByDefault(Return(appleAt({1.2, 0.0, 1.0}, 0)));
  services::FruitInstance far;
  far.id = 7;
  far.position = Eigen::Vector3d(1.2, 0.30, 1.0);  // another apple, 30 cm away
  far.confirmed = true;
  ON_CALL(fruit_map, instances(_)).WillByDefault(::testing::Invoke([&](bool) {
    far.last_seen = clock->now();
    return std::vector<services::FruitInstance>{far};
  }));
  EXPECT_CALL(perception, track(4)).WillOnce(Return(true));
  EXPECT_CALL(perception, track(7)).Times(0);
  build("<HoldStandoff target=\"4\" max_lost=\"1.0\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.5), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.6), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("HoldStandoff"), HasSubstr("not seen"));
}

TEST_F(HoldStandoffTest, FailsAndHoldsWhenTheTargetIsGone) {
  EXPECT_CALL(perception, target())
      .WillOnce(Return(appleAt({1.2, 0.0, 1.0}, 0)))
      .WillOnce(Return(services::TargetEstimate{}));
  build("<HoldStandoff target=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(perception, stopTracking()).Times(1);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("HoldStandoff"), HasSubstr("no track and no map estimate"));
}

TEST_F(HoldStandoffTest, FailsWhenPerceptionCannotTrackTheId) {
  EXPECT_CALL(perception, track(5)).WillOnce(Return(false));
  EXPECT_CALL(flight, setSetpoint(_)).Times(0);
  build("<HoldStandoff target=\"5\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("HoldStandoff"), HasSubstr("not in the map"));
}

TEST_F(HoldStandoffTest, TimesOutBeforeTheDurationAndHolds) {
  restingAt({1.2, 0.0, 1.0});
  build("<HoldStandoff target=\"4\" duration=\"30\" timeout=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(3.9), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(perception, stopTracking()).Times(1);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("HoldStandoff"), HasSubstr("timed out"));
}

TEST_F(HoldStandoffTest, HaltedHoldsAndStopsTracking) {
  restingAt({1.2, 0.0, 1.0});
  build("<HoldStandoff target=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(perception, stopTracking()).Times(1);
  tree.haltTree();
}

TEST_F(HoldStandoffTest, FailsAndHoldsWhenTheSetpointIsRefused) {
  restingAt({1.2, 0.0, 1.0});
  EXPECT_CALL(flight, setSetpoint(_)).WillOnce(Return(FlightCommandResult::refused("not flying")));
  EXPECT_CALL(flight, holdPosition()).Times(1);
  build("<HoldStandoff target=\"4\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
}

}  // namespace
}  // namespace dronebee::testing
