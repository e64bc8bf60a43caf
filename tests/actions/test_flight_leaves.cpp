// ArmMotors, TakeOff, Hover, Land, Disarm on mocked flight control and localization: success,
// failure, timeout and halt, on a SimClock the test advances.
#include "tests/mocks/leaf_test_fixture.hpp"

namespace dronebee::testing {
namespace {

using services::FlightCommandResult;
using services::FlightPhase;
using ::testing::AllOf;
using ::testing::DoubleNear;
using ::testing::Field;
using ::testing::HasSubstr;
using ::testing::InSequence;

class FlightLeaves : public LeafTest {};

// ---- ArmMotors ------------------------------------------------------------------------------

TEST_F(FlightLeaves, ArmMotorsArmsAndSucceedsWhenTheMotorsIdle) {
  EXPECT_CALL(flight, phase())
      .WillOnce(Return(FlightPhase::kDisarmed))
      .WillOnce(Return(FlightPhase::kDisarmed))
      .WillRepeatedly(Return(FlightPhase::kIdle));
  EXPECT_CALL(flight, arm()).WillOnce(Return(FlightCommandResult::ok()));
  build("<ArmMotors/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(FlightLeaves, ArmMotorsSucceedsAtOnceWhenAlreadyArmed) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kIdle));
  EXPECT_CALL(flight, arm()).Times(0);
  build("<ArmMotors/>");
  EXPECT_EQ(tick(), NodeStatus::SUCCESS);
}

TEST_F(FlightLeaves, ArmMotorsFailsWhenRefused) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kDisarmed));
  EXPECT_CALL(flight, arm()).WillOnce(Return(FlightCommandResult::refused("no state estimate yet")));
  build("<ArmMotors/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("ArmMotors"), HasSubstr("no state estimate yet"));
}

TEST_F(FlightLeaves, ArmMotorsTimesOutAndDisarms) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kDisarmed));
  EXPECT_CALL(flight, disarm()).Times(1);
  build("<ArmMotors timeout=\"1.0\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.98), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("ArmMotors"), HasSubstr("timed out after 1 s"));
}

TEST_F(FlightLeaves, ArmMotorsHaltedDisarms) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kDisarmed));
  build("<ArmMotors/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, disarm()).Times(1);
  tree.haltTree();
}

// ---- TakeOff --------------------------------------------------------------------------------

TEST_F(FlightLeaves, TakeOffClimbsToTheAltitudeAndSucceedsWhenFlying) {
  EXPECT_CALL(flight, takeOff(1.5)).WillOnce(Return(FlightCommandResult::ok()));
  EXPECT_CALL(flight, phase()).WillOnce(Return(FlightPhase::kTakingOff)).WillOnce(Return(FlightPhase::kFlying));
  build("<TakeOff altitude=\"1.5\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(FlightLeaves, TakeOffFailsWhenRefused) {
  EXPECT_CALL(flight, takeOff(1.0)).WillOnce(Return(FlightCommandResult::refused("not armed")));
  build("<TakeOff/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("TakeOff"), HasSubstr("not armed"));
}

TEST_F(FlightLeaves, TakeOffTimesOutAndHoldsPosition) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kTakingOff));
  EXPECT_CALL(flight, holdPosition()).Times(1);
  build("<TakeOff/>");  // default timeout 20 s
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(19.9), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::FAILURE);
}

TEST_F(FlightLeaves, TakeOffHaltedHoldsPosition) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kTakingOff));
  build("<TakeOff/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  tree.haltTree();
}

TEST_F(FlightLeaves, TakeOffRejectsABadAltitudeLiteralAtBuildTime) {
  EXPECT_THROW(build("<TakeOff altitude=\"1.o\"/>"), bt::BuildError);
}

// ---- Hover ----------------------------------------------------------------------------------

TEST_F(FlightLeaves, HoverHoldsXYAndYawAtTheAltitudeUntilStableAndWritesTheObservationPose) {
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0.3, -0.2, 0.9}, 0.5)));
  EXPECT_CALL(flight, goTo(Eigen::Vector3d(0.3, -0.2, 1.2), DoubleNear(0.5, 1e-9)))
      .WillOnce(Return(FlightCommandResult::ok()));
  EXPECT_CALL(flight, setpointReached(AllOf(Field(&services::SetpointTolerance::position, 0.04),
                                            Field(&services::SetpointTolerance::hold_time, 1.5))))
      .WillOnce(Return(false))
      .WillOnce(Return(true));
  build("<Hover altitude=\"1.2\" tolerance=\"0.04\" stable_time=\"1.5\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
  const auto obs = tree.rootBlackboard()->get<std::vector<double>>("observation_pose");
  ASSERT_TRUE(obs);
  ASSERT_EQ(obs->size(), 4u);
  EXPECT_DOUBLE_EQ((*obs)[0], 0.3);
  EXPECT_DOUBLE_EQ((*obs)[1], -0.2);
  EXPECT_DOUBLE_EQ((*obs)[2], 1.2);
  EXPECT_NEAR((*obs)[3], 0.5, 1e-9);
}

TEST_F(FlightLeaves, HoverWaitsForAHealthyEstimateAndFailsWhenRefused) {
  ON_CALL(localization, estimate())
      .WillByDefault(Return(estimateAt({0, 0, 1}, 0.0, services::LocalizationHealth::kStale)));
  EXPECT_CALL(flight, goTo(_, _)).Times(0);
  build("<Hover timeout=\"1\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);  // holds, waiting for the estimate
  EXPECT_THAT(failureReason("Hover"), HasSubstr("localization is stale"));
  EXPECT_EQ(tickAfter(1.0), NodeStatus::FAILURE);
  ::testing::Mock::VerifyAndClearExpectations(&flight);
  ON_CALL(flight, phase()).WillByDefault(Return(services::FlightPhase::kFlying));

  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0, 0, 1})));
  EXPECT_CALL(flight, goTo(_, _)).WillOnce(Return(FlightCommandResult::refused("not flying")));
  build("<Hover/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("Hover"), HasSubstr("not flying"));
}

TEST_F(FlightLeaves, HoverTimesOutAndHoldsPosition) {
  build("<Hover timeout=\"3\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_EQ(tickAfter(3.0), NodeStatus::FAILURE);
  EXPECT_FALSE(tree.rootBlackboard()->get<std::vector<double>>("observation_pose"));
}

TEST_F(FlightLeaves, HoverHaltedHoldsPosition) {
  build("<Hover/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  tree.haltTree();
}

// ---- Land -----------------------------------------------------------------------------------

TEST_F(FlightLeaves, LandDescendsAndSucceedsOnTouchDown) {
  EXPECT_CALL(flight, land()).WillOnce(Return(FlightCommandResult::ok()));
  EXPECT_CALL(flight, phase())
      .WillOnce(Return(FlightPhase::kFlying))
      .WillOnce(Return(FlightPhase::kLanding))
      .WillOnce(Return(FlightPhase::kIdle));
  build("<Land/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(FlightLeaves, LandSucceedsAtOnceOnTheGround) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kDisarmed));
  EXPECT_CALL(flight, land()).Times(0);
  build("<Land/>");
  EXPECT_EQ(tick(), NodeStatus::SUCCESS);
}

TEST_F(FlightLeaves, LandFailsWhenRefused) {
  EXPECT_CALL(flight, land()).WillOnce(Return(FlightCommandResult::refused("not flying")));
  build("<Land/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
}

TEST_F(FlightLeaves, LandTimesOutButKeepsTheDescentCommanded) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kLanding));
  EXPECT_CALL(flight, land()).Times(1);
  EXPECT_CALL(flight, holdPosition()).Times(0);
  EXPECT_CALL(flight, setSetpoint(_)).Times(0);
  build("<Land timeout=\"5\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(5.0), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("Land"), HasSubstr("timed out"));
}

TEST_F(FlightLeaves, LandHaltedKeepsDescending) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kLanding));
  build("<Land/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(0);
  EXPECT_CALL(flight, setSetpoint(_)).Times(0);
  EXPECT_CALL(flight, goTo(_, _)).Times(0);
  tree.haltTree();
}

// ---- Disarm ---------------------------------------------------------------------------------

TEST_F(FlightLeaves, DisarmStopsTheMotorsOnTheGround) {
  EXPECT_CALL(flight, phase()).WillOnce(Return(FlightPhase::kIdle)).WillOnce(Return(FlightPhase::kDisarmed));
  EXPECT_CALL(flight, disarm()).WillOnce(Return(FlightCommandResult::ok()));
  build("<Disarm/>");
  EXPECT_EQ(tick(), NodeStatus::SUCCESS);
}

TEST_F(FlightLeaves, DisarmFailsInTheAir) {
  EXPECT_CALL(flight, disarm()).WillOnce(Return(FlightCommandResult::refused("not on the ground")));
  build("<Disarm/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("Disarm"), HasSubstr("not on the ground"));
}

TEST_F(FlightLeaves, DisarmTimesOutAndHaltsWithoutCommands) {
  ON_CALL(flight, phase()).WillByDefault(Return(FlightPhase::kIdle));
  EXPECT_CALL(flight, disarm()).Times(2);  // one per activation
  build("<Disarm timeout=\"0.5\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.5), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(0);
  tree.haltTree();
}

}  // namespace
}  // namespace dronebee::testing
