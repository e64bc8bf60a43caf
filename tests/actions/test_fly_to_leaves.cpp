// Retreat, Deliver, ReturnToHover: where they fly, arrival, failure, timeout and halt.
#include "tests/mocks/leaf_test_fixture.hpp"

#include <cmath>

namespace dronebee::testing {
namespace {

using services::FlightCommandResult;
using ::testing::DoubleNear;
using ::testing::Field;
using ::testing::HasSubstr;

MATCHER_P2(Near3, expected, tol, "") {
  return (arg - expected).cwiseAbs().maxCoeff() <= tol;
}

class FlyToLeaves : public LeafTest {};

TEST_F(FlyToLeaves, RetreatPullsBackAlongMinusBodyXAtTheSameHeightAndHeading) {
  const double yaw = M_PI / 2;  // facing +y: backward is -y
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({1.0, 2.0, 1.1}, yaw)));
  EXPECT_CALL(flight, goTo(Near3(Eigen::Vector3d(1.0, 1.6, 1.1), 1e-9), DoubleNear(yaw, 1e-9)))
      .WillOnce(Return(FlightCommandResult::ok()));
  EXPECT_CALL(flight, setpointReached(Field(&services::SetpointTolerance::position, 0.05)))
      .WillOnce(Return(false))
      .WillOnce(Return(true));
  build("<Retreat distance=\"0.4\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(FlyToLeaves, RetreatFailsWhenTheGoToIsRefused) {
  EXPECT_CALL(flight, goTo(_, _)).WillOnce(Return(FlightCommandResult::refused("not flying")));
  build("<Retreat/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("Retreat"), HasSubstr("not flying"));
}

TEST_F(FlyToLeaves, RetreatTimesOutAndHoldsPosition) {
  build("<Retreat stuck_time=\"0\"/>");  // default timeout 10 s; no held-fast check
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(9.9), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::FAILURE);
}

TEST_F(FlyToLeaves, RetreatFailsAtOnceWhenThePullDoesNotMoveTheVehicle) {
  // Jaw closed on trellis wood: the vehicle stays where it was (the mock never moves).
  build("<Retreat stuck_time=\"2.5\" stuck_distance=\"0.02\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(2.4), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("Retreat"), HasSubstr("held fast"));
}

TEST_F(FlyToLeaves, RetreatKeepsPullingWhileTheVehicleMovesBack) {
  // An apple on its stem: slow at first, but the vehicle does move back.
  EXPECT_CALL(localization, estimate())
      .WillOnce(Return(estimateAt({1.0, 0.0, 1.0})))
      .WillRepeatedly(Return(estimateAt({0.97, 0.0, 1.0})));
  build("<Retreat stuck_time=\"2.5\" stuck_distance=\"0.02\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(2.5), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(3.0), NodeStatus::RUNNING);
}

TEST_F(FlyToLeaves, RetreatArrivesOnPositionAloneAtAnySpeed) {
  EXPECT_CALL(flight,
              setpointReached(::testing::AllOf(Field(&services::SetpointTolerance::position, 0.18),
                                               Field(&services::SetpointTolerance::velocity, ::testing::Gt(10.0)))))
      .WillOnce(Return(true));
  build("<Retreat distance=\"0.25\" tolerance=\"0.18\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(FlyToLeaves, AFlightWaitsForLocalizationToComeBackInsteadOfFailing) {
  // SLAM drops out for a few hundred ms: the leaf holds and flies once the estimate is back.
  EXPECT_CALL(localization, estimate())
      .WillOnce(Return(estimateAt({0.5, 0.0, 1.0}, 0.0, services::LocalizationHealth::kStale)))
      .WillOnce(Return(estimateAt({0.5, 0.0, 1.0}, 0.0, services::LocalizationHealth::kStale)))
      .WillRepeatedly(Return(estimateAt({0.5, 0.0, 1.0})));
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_CALL(flight, goTo(Near3(Eigen::Vector3d(-0.5, -1.0, 1.0), 1e-12), _))
      .WillOnce(Return(FlightCommandResult::ok()));
  build("<Deliver/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);  // still stale: no go-to yet
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);  // back: flies
}

TEST_F(FlyToLeaves, AFlightThatNeverGetsAnEstimateTimesOut) {
  ON_CALL(localization, estimate())
      .WillByDefault(Return(estimateAt({0, 0, 1}, 0.0, services::LocalizationHealth::kDiverged)));
  EXPECT_CALL(flight, goTo(_, _)).Times(0);
  build("<Deliver timeout=\"1\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.5), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.5), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("Deliver"), HasSubstr("timed out"));
}

TEST_F(FlyToLeaves, RetreatHaltedHoldsPosition) {
  build("<Retreat/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  tree.haltTree();
}

TEST_F(FlyToLeaves, DeliverFliesToTheSpotKeepingTheHeading) {
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0.5, 0.0, 1.0}, 0.3)));
  EXPECT_CALL(flight, goTo(Near3(Eigen::Vector3d(-0.5, -1.0, 1.0), 1e-12), DoubleNear(0.3, 1e-9)))
      .WillOnce(Return(FlightCommandResult::ok()));
  EXPECT_CALL(flight, setpointReached(Field(&services::SetpointTolerance::position, 0.10))).WillOnce(Return(true));
  build("<Deliver/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(FlyToLeaves, DeliverArrivesBelowItsArrivalSpeed) {
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0.5, 0.0, 1.0})));
  ON_CALL(flight, goTo(_, _)).WillByDefault(Return(FlightCommandResult::ok()));
  EXPECT_CALL(flight, setpointReached(::testing::AllOf(Field(&services::SetpointTolerance::position, 0.10),
                                                       Field(&services::SetpointTolerance::velocity, 0.25))))
      .WillOnce(Return(false))
      .WillOnce(Return(true));
  build("<Deliver arrival_speed=\"0.25\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(FlyToLeaves, DeliverWithARadiusStopsAtTheNearEdgeOfTheBasket) {
  // From (0.5, 0, 1) to the spot (-0.5, -1): 0.2 m short of it along the way there.
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0.5, 0.0, 1.0})));
  const Eigen::Vector3d edge = Eigen::Vector3d(-0.5, -1.0, 1.0) + 0.2 * Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_CALL(flight, goTo(Near3(edge, 1e-12), _)).WillOnce(Return(FlightCommandResult::ok()));
  build("<Deliver radius=\"0.2\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
}

TEST_F(FlyToLeaves, DeliverWithARadiusFliesNowhereWhenAlreadyOverTheBasket) {
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({-0.45, -1.0, 1.2})));
  EXPECT_CALL(flight, goTo(Near3(Eigen::Vector3d(-0.45, -1.0, 1.0), 1e-12), _))
      .WillOnce(Return(FlightCommandResult::ok()));
  build("<Deliver radius=\"0.2\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
}

TEST_F(FlyToLeaves, DeliverFailsOnASpotThatIsNotThreeNumbers) {
  EXPECT_CALL(flight, goTo(_, _)).Times(0);
  build("<Deliver spot=\"1;2\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("Deliver"), HasSubstr("x;y;z"));
}

TEST_F(FlyToLeaves, DeliverTimesOutAndHaltHoldsPosition) {
  build("<Deliver spot=\"0;0;1\" timeout=\"2\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(2);
  EXPECT_EQ(tickAfter(2.0), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  tree.haltTree();
}

TEST_F(FlyToLeaves, ReturnToHoverGoesWhereHoverSettled) {
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0.2, 0.1, 0.8}, 0.25)));
  ON_CALL(flight, goTo(_, _)).WillByDefault(Return(FlightCommandResult::ok()));
  ON_CALL(flight, setpointReached(_)).WillByDefault(Return(true));
  EXPECT_CALL(flight, goTo(_, _)).Times(::testing::AnyNumber());  // Deliver's
  EXPECT_CALL(flight, goTo(Near3(Eigen::Vector3d(0.2, 0.1, 1.0), 1e-12), DoubleNear(0.25, 1e-9))).Times(2);
  build("<Sequence><Hover altitude=\"1.0\"/><Deliver/><ReturnToHover/></Sequence>");
  NodeStatus s = tick();
  for (int i = 0; i < 10 && s == NodeStatus::RUNNING; ++i) s = tickAfter(0.02);
  EXPECT_EQ(s, NodeStatus::SUCCESS);
}

TEST_F(FlyToLeaves, ReturnToHoverFailsWithoutAnObservationPose) {
  EXPECT_CALL(flight, goTo(_, _)).Times(0);
  build("<ReturnToHover/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("ReturnToHover"), HasSubstr("no observation pose"));
}

TEST_F(FlyToLeaves, ReturnToHoverTimesOutAndHaltHoldsPosition) {
  build("<ReturnToHover observation=\"0;0;1;0\" timeout=\"1\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(2);
  EXPECT_EQ(tickAfter(1.0), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  tree.haltTree();
}

}  // namespace
}  // namespace dronebee::testing
