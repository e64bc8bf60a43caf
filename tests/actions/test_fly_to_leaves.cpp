// Retreat, Deliver, ReturnToHover: where they fly, arrival, failure, timeout and halt.
#include "tests/mocks/leaf_test_fixture.hpp"

#include <cmath>

namespace dronebee::testing {
namespace {

using services::FlightCommandResult;
using ::testing::DoubleNear;
using ::testing::Field;
using ::testing::HasSubstr;

MATCHER_P2(Near3, expected, tol, "") { return (arg - expected).cwiseAbs().maxCoeff() <= tol; }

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
  build("<Retreat/>");  // default timeout 10 s
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(9.9), NodeStatus::RUNNING);
  EXPECT_CALL(flight, holdPosition()).Times(1);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::FAILURE);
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
  EXPECT_CALL(flight, setpointReached(Field(&services::SetpointTolerance::position, 0.10)))
      .WillOnce(Return(true));
  build("<Deliver/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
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

TEST_F(FlyToLeaves, ReturnToHoverAltitudeOverridesTheObservationHeight) {
  tree = bt::Tree();
  auto bb = bt::Blackboard::create();
  bb->set<std::vector<double>>("observation_pose", {1.0, 2.0, 1.0, 0.0});
  EXPECT_CALL(flight, goTo(Near3(Eigen::Vector3d(1.0, 2.0, 1.4), 1e-12), DoubleNear(0.0, 1e-12)))
      .WillOnce(Return(FlightCommandResult::ok()));
  tree = factory.createTreeFromText(wrap("<ReturnToHover altitude=\"1.4\"/>"), bb);
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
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
