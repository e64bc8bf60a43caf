// OpenGripper, Grasp, Release: stroke-confirmed success and failure, timeout and halt (the jaw
// stops where it is).
#include "tests/mocks/leaf_test_fixture.hpp"

namespace dronebee::testing {
namespace {

using services::GripState;
using ::testing::HasSubstr;

class GripperLeaves : public LeafTest {};

TEST_F(GripperLeaves, OpenGripperOpensAndSucceedsWhenTheStrokeSettlesOpen) {
  EXPECT_CALL(gripper, open()).Times(1);
  EXPECT_CALL(gripper, status())
      .WillOnce(Return(gripAt(GripState::kMoving, 0.05)))
      .WillOnce(Return(gripAt(GripState::kOpen)));
  build("<OpenGripper/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);  // feedback is read from the next tick on
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(GripperLeaves, OpenGripperTimesOutAndFreezesTheJaw) {
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kMoving, 0.04)));
  build("<OpenGripper/>");  // default timeout 5 s (the full 10 cm stroke takes 2.5 s at 40 mm/s)
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(4.9), NodeStatus::RUNNING);
  EXPECT_CALL(gripper, setStroke(0.04)).Times(1);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("OpenGripper"), HasSubstr("timed out"));
}

TEST_F(GripperLeaves, OpenGripperHaltedStopsTheJawWhereItIs) {
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kMoving, 0.07)));
  build("<OpenGripper/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(gripper, setStroke(0.07)).Times(1);
  EXPECT_CALL(gripper, close()).Times(0);
  tree.haltTree();
}

TEST_F(GripperLeaves, GraspSucceedsWhenTheStrokeStopsShortOfClosed) {
  EXPECT_CALL(gripper, close()).Times(1);
  EXPECT_CALL(gripper, status())
      .WillOnce(Return(gripAt(GripState::kMoving, 0.03)))
      .WillOnce(Return(gripAt(GripState::kHolding, 0.06)));
  build("<Grasp/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(GripperLeaves, GraspFailsWhenTheJawClosesEmpty) {
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kClosedEmpty, 0.1)));
  build("<Grasp/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("Grasp"), HasSubstr("closed empty"));
}

TEST_F(GripperLeaves, GraspDoesNotTakeTheOpenJawOfBeforeTheCommandForItsResult) {
  // The feedback still says open right after close(): keep waiting.
  build("<Grasp/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
}

TEST_F(GripperLeaves, GraspTimesOutAndHaltFreezesTheJaw) {
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kMoving, 0.05)));
  build("<Grasp timeout=\"1\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(gripper, setStroke(0.05)).Times(2);
  EXPECT_CALL(gripper, open()).Times(0);
  EXPECT_EQ(tickAfter(1.0), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  tree.haltTree();
}

TEST_F(GripperLeaves, ReleaseOpensTheJaw) {
  EXPECT_CALL(gripper, open()).Times(1);
  EXPECT_CALL(gripper, status())
      .WillOnce(Return(gripAt(GripState::kHolding, 0.06)))  // where it starts from
      .WillOnce(Return(gripAt(GripState::kMoving, 0.03)))
      .WillOnce(Return(gripAt(GripState::kOpen)));
  build("<Release/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);  // fully open is asked for
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(GripperLeaves, ReleaseWithOpenedBySucceedsOnceTheFingersOpenedThatFar) {
  EXPECT_CALL(gripper, open()).Times(1);
  EXPECT_CALL(gripper, status())
      .WillOnce(Return(gripAt(GripState::kHolding, 0.060)))  // contact stroke
      .WillOnce(Return(gripAt(GripState::kMoving, 0.050)))
      .WillOnce(Return(gripAt(GripState::kMoving, 0.044)));
  build("<Release opened_by=\"0.015\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.25), NodeStatus::RUNNING);  // 10 mm: maybe still touching
  EXPECT_EQ(tickAfter(0.15), NodeStatus::SUCCESS);  // 16 mm: let go, the jaw opens on
}

TEST_F(GripperLeaves, ReleaseTimesOutAndHaltStopsTheJaw) {
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kHolding, 0.06)));
  build("<Release timeout=\"2\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(gripper, setStroke(0.06)).Times(2);
  EXPECT_EQ(tickAfter(2.0), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  tree.haltTree();
}

}  // namespace
}  // namespace dronebee::testing
