// DetectFruit, SelectTarget, MarkTarget on mocked perception, instance map and localization.
#include "tests/mocks/leaf_test_fixture.hpp"

#include <stdexcept>

namespace dronebee::testing {
namespace {

using services::FruitState;
using ::testing::AllOf;
using ::testing::DoubleNear;
using ::testing::Field;
using ::testing::HasSubstr;

services::PerceptionStatus framesSoFar(long frames) {
  services::PerceptionStatus s;
  s.frames = frames;
  return s;
}

services::FruitInstance fruit(int id, FruitState state) {
  services::FruitInstance f;
  f.id = id;
  f.state = state;
  f.confirmed = true;
  return f;
}

class FruitLeaves : public LeafTest {};

// ---- DetectFruit ----------------------------------------------------------------------------

TEST_F(FruitLeaves, DetectFruitMapsForTheObserveTimeThenCountsTheApplesNotHarvestedYet) {
  EXPECT_CALL(perception, setMinConfidence(0.7)).Times(1);
  EXPECT_CALL(perception, setMapping(true)).Times(1);
  EXPECT_CALL(perception, setMapping(false)).Times(0);
  EXPECT_CALL(perception, status())
      .WillOnce(Return(framesSoFar(0)))
      .WillOnce(Return(framesSoFar(2)))  // at 1.0 s: too few frames yet
      .WillRepeatedly(Return(framesSoFar(6)));
  EXPECT_CALL(fruit_map, instances(false))
      .WillOnce(
          Return(std::vector<services::FruitInstance>{fruit(1, FruitState::kSeen), fruit(2, FruitState::kDelivered),
                                                      fruit(3, FruitState::kTargeted), fruit(4, FruitState::kFailed)}));
  build("<DetectFruit min_confidence=\"0.7\" count=\"{apples_left}\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.5), NodeStatus::RUNNING);  // observing
  EXPECT_EQ(tickAfter(0.5), NodeStatus::RUNNING);  // 1 s, 2 frames < 5
  EXPECT_EQ(tickAfter(0.1), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("apples_left").value(), 2);
}

TEST_F(FruitLeaves, DetectFruitSucceedsWithZeroWhenTheMapIsEmpty) {
  ON_CALL(perception, status()).WillByDefault(Return(framesSoFar(30)));
  build("<DetectFruit observe_time=\"0.2\" min_frames=\"0\" count=\"{n}\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.2), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n").value(), 0);
}

TEST_F(FruitLeaves, DetectFruitTimesOutWithoutFramesAndLeavesMappingOn) {
  EXPECT_CALL(perception, setMapping(true)).Times(1);
  EXPECT_CALL(perception, setMapping(false)).Times(0);
  build("<DetectFruit/>");  // default timeout 5 s
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(4.9), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("DetectFruit"), HasSubstr("timed out"));
}

TEST_F(FruitLeaves, DetectFruitHaltedCommandsNothing) {
  build("<DetectFruit/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(perception, setMapping(_)).Times(0);
  EXPECT_CALL(flight, holdPosition()).Times(0);
  tree.haltTree();
  EXPECT_EQ(node("DetectFruit").status(), NodeStatus::IDLE);
}

// ---- SelectTarget ---------------------------------------------------------------------------

TEST_F(FruitLeaves, SelectTargetQueriesFromTheVehiclePoseMarksTheAppleTargetedAndOutputsIt) {
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({1.0, 0.0, 1.0}, 0.0)));
  const Eigen::Vector3d camera = Eigen::Vector3d(1.0, 0.0, 1.0) + services::VehicleGeometry{}.camera_body;
  EXPECT_CALL(fruit_map, selectTarget(AllOf(Field(&services::TargetQuery::policy, "lowest_first"),
                                            Field(&services::TargetQuery::viewpoint, camera),
                                            Field(&services::TargetQuery::vehicle, Eigen::Vector3d(1.0, 0.0, 1.0)),
                                            Field(&services::TargetQuery::max_range, DoubleNear(2.0, 1e-12)))))
      .WillOnce(Return(std::optional<int>(7)));
  EXPECT_CALL(fruit_map, markState(7, FruitState::kTargeted)).WillOnce(Return(true));
  build("<SelectTarget policy=\"lowest_first\" max_range=\"2.0\" target=\"{target}\"/>");
  EXPECT_EQ(tick(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("target").value(), 7);
}

TEST_F(FruitLeaves, SelectTargetFailsWhenNoAppleIsLeftOrThePolicyIsUnknown) {
  EXPECT_CALL(fruit_map, markState(_, _)).Times(0);
  build("<SelectTarget target=\"{target}\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);

  EXPECT_CALL(fruit_map, selectTarget(_)).WillOnce(::testing::Throw(std::invalid_argument("unknown policy")));
  build("<SelectTarget policy=\"tallest\" target=\"{target}\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  ASSERT_FALSE(log.records.empty());
  EXPECT_EQ(log.records.back().service, "fruit_map/select_target");
  EXPECT_FALSE(log.records.back().ok);
}

TEST_F(FruitLeaves, SelectTargetWaitsOutAnUnhealthyEstimateThenSelects) {
  // The pose stream goes stale for a few tenths of a second now and then: that is not "no apple
  // left", which would end the harvest loop.
  ON_CALL(localization, estimate())
      .WillByDefault(Return(estimateAt({0, 0, 1}, 0.0, services::LocalizationHealth::kStale)));
  EXPECT_CALL(fruit_map, selectTarget(_)).Times(0);
  build("<SelectTarget target=\"{target}\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.3), NodeStatus::RUNNING);
  ::testing::Mock::VerifyAndClearExpectations(&fruit_map);

  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0, 0, 1})));
  EXPECT_CALL(fruit_map, selectTarget(_)).WillOnce(Return(std::optional<int>(4)));
  EXPECT_CALL(fruit_map, markState(4, FruitState::kTargeted)).WillOnce(Return(true));
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("target").value(), 4);
}

TEST_F(FruitLeaves, SelectTargetFailsWhenTheEstimateStaysUnhealthyPastItsTimeout) {
  ON_CALL(localization, estimate())
      .WillByDefault(Return(estimateAt({0, 0, 1}, 0.0, services::LocalizationHealth::kDiverged)));
  EXPECT_CALL(fruit_map, selectTarget(_)).Times(0);
  EXPECT_CALL(fruit_map, markState(_, _)).Times(0);
  build("<SelectTarget target=\"{target}\" timeout=\"1.0\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.9), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.2), NodeStatus::FAILURE);
}

// ---- MarkTarget -----------------------------------------------------------------------------

TEST_F(FruitLeaves, MarkTargetRecordsTheState) {
  EXPECT_CALL(fruit_map, markState(3, FruitState::kDelivered)).WillOnce(Return(true));
  build("<MarkTarget target=\"3\" state=\"delivered\"/>");
  EXPECT_EQ(tick(), NodeStatus::SUCCESS);
}

TEST_F(FruitLeaves, MarkTargetFailsForAnUnknownIdOrAnUnsetTarget) {
  EXPECT_CALL(fruit_map, markState(9, FruitState::kFailed)).WillOnce(Return(false));
  build("<MarkTarget target=\"9\" state=\"failed\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  build("<MarkTarget target=\"{target}\" state=\"failed\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
}

TEST_F(FruitLeaves, MarkTargetRejectsAnUnknownStateLiteralAtBuildTime) {
  try {
    build("<MarkTarget target=\"1\" state=\"eaten\"/>");
    FAIL() << "built";
  } catch (const bt::BuildError& e) {
    EXPECT_THAT(e.what(), HasSubstr("eaten"));
    EXPECT_THAT(e.what(), HasSubstr("delivered"));
  }
}

}  // namespace
}  // namespace dronebee::testing
