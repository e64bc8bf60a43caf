// PreshapeJaw: the stroke that fits the map's apple plus the margin, full opening without a
// radius, success once the stroke settles there, timeout and halt (the jaw stops where it is).
#include <cmath>

#include "actions/preshape_jaw.hpp"
#include "tests/mocks/leaf_test_fixture.hpp"

namespace dronebee::testing {
namespace {

using services::GripState;
using ::testing::DoubleNear;
using ::testing::HasSubstr;

class PreshapeJawTest : public LeafTest {
 protected:
  // The fixture's vehicle is at (0, 0, 1): the jaw about 0.84 m ahead; apples default 1 m further.
  static services::FruitInstance apple(int id, double radius, const Eigen::Vector3d& at = {1.84, 0.0, 0.95}) {
    services::FruitInstance f;
    f.id = id;
    f.position = at;
    f.radius = radius;
    f.confirmed = true;
    return f;
  }
  const services::VehicleGeometry geometry;
};

TEST_F(PreshapeJawTest, OpensToTheApplesRadiusPlusTheMarginAndSucceedsWhenSettledThere) {
  // 4.5 cm apple + 3 cm: a 7.5 cm fingertip circle, (9 - 7.5) / (9 - 1.2) x 10 cm = 19.2 mm of stroke.
  ON_CALL(fruit_map, instance(7)).WillByDefault(Return(apple(7, 0.045)));
  const double stroke = (0.09 - 0.075) / (0.09 - 0.012) * 0.10;
  EXPECT_NEAR(geometry.strokeForJawRadius(0.075), stroke, 1e-12);
  EXPECT_CALL(gripper, setStroke(DoubleNear(stroke, 1e-12))).Times(1);
  EXPECT_CALL(gripper, status())
      .WillOnce(Return(gripAt(GripState::kOpen, 0.0)))  // at start
      .WillOnce(Return(gripAt(GripState::kMoving, 0.010)))
      .WillOnce(Return(gripAt(GripState::kMoving, 0.017)))
      .WillOnce(Return(gripAt(GripState::kPartlyOpen, stroke + 0.001)));
  build("<PreshapeJaw target=\"7\" margin=\"0.03\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::SUCCESS);
}

TEST_F(PreshapeJawTest, ABigAppleOpensTheJawFully) {
  ON_CALL(fruit_map, instance(7)).WillByDefault(Return(apple(7, 0.065)));  // 6.5 + 3 cm > 9 cm
  EXPECT_CALL(gripper, setStroke(0.0)).Times(1);
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kOpen, 0.0)));
  build("<PreshapeJaw target=\"7\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(PreshapeJawTest, WithoutARadiusItOpensFully) {
  ON_CALL(fruit_map, instance(_)).WillByDefault(Return(std::nullopt));
  EXPECT_CALL(gripper, setStroke(0.0)).Times(1);
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kOpen, 0.0)));
  build("<PreshapeJaw target=\"3\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(PreshapeJawTest, AtTheAppleItOpensFully) {
  // A retry starts with the jaw at the apple (and maybe at the wood): closing the fingers there
  // would catch whatever is between them.
  const Eigen::Vector3d jaw = geometry.jawInWorld({0.0, 0.0, 1.0}, Eigen::Quaterniond::Identity());
  ON_CALL(fruit_map, instance(7)).WillByDefault(Return(apple(7, 0.045, jaw + Eigen::Vector3d(0.05, 0, 0))));
  EXPECT_CALL(gripper, setStroke(0.0)).Times(1);
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kOpen, 0.0)));
  build("<PreshapeJaw target=\"7\" min_distance=\"0.15\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::SUCCESS);
}

TEST_F(PreshapeJawTest, OpensFullyWhenTheJawReachesTheAppleBeforeTheFingersHaveClosed) {
  // The approach line brings the jaw to the apple while the fingers still close toward the fit.
  const Eigen::Vector3d at(1.84, 0.0, 0.95);
  ON_CALL(fruit_map, instance(7)).WillByDefault(Return(apple(7, 0.045, at)));
  ::testing::InSequence order;
  EXPECT_CALL(gripper, setStroke(::testing::Gt(0.0))).Times(1);
  EXPECT_CALL(gripper, setStroke(0.0)).Times(1);
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kMoving, 0.008)));
  build("<PreshapeJaw target=\"7\" min_distance=\"0.15\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::RUNNING);  // still far: closing on
  // The vehicle is now 0.9 m further on: the jaw 0.1 m before the apple.
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0.9, 0.0, 1.0})));
  EXPECT_EQ(tickAfter(0.1), NodeStatus::RUNNING);  // opening
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kOpen, 0.0)));
  EXPECT_EQ(tickAfter(0.1), NodeStatus::SUCCESS);
}

TEST_F(PreshapeJawTest, FailsAtOnceWhenTheFingersMeetSomethingOnTheWayIn) {
  ON_CALL(fruit_map, instance(7)).WillByDefault(Return(apple(7, 0.045)));
  EXPECT_CALL(gripper, status())
      .WillOnce(Return(gripAt(GripState::kOpen, 0.0)))  // at start: open
      .WillOnce(Return(gripAt(GripState::kMoving, 0.008)))
      .WillOnce(Return(gripAt(GripState::kPartlyOpen, 0.011)));  // stalled short of 19 mm
  build("<PreshapeJaw target=\"7\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("PreshapeJaw"), HasSubstr("between the fingers"));
}

TEST_F(PreshapeJawTest, ANegativeMarginFails) {
  EXPECT_CALL(gripper, setStroke(_)).Times(0);
  build("<PreshapeJaw target=\"3\" margin=\"-0.01\"/>");
  EXPECT_EQ(tick(), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("PreshapeJaw"), HasSubstr("margin"));
}

TEST_F(PreshapeJawTest, TimesOutAndHaltStopsTheJawWhereItIs) {
  ON_CALL(fruit_map, instance(7)).WillByDefault(Return(apple(7, 0.04)));
  ON_CALL(gripper, status()).WillByDefault(Return(gripAt(GripState::kMoving, 0.012)));
  build("<PreshapeJaw target=\"7\" timeout=\"1\"/>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_CALL(gripper, setStroke(0.012)).Times(2);  // frozen at the timeout, then at the halt
  EXPECT_CALL(gripper, setStroke(DoubleNear(geometry.strokeForJawRadius(0.07), 1e-12)))
      .Times(1);  // ticked again: restarts
  EXPECT_EQ(tickAfter(1.0), NodeStatus::FAILURE);
  EXPECT_THAT(failureReason("PreshapeJaw"), HasSubstr("timed out"));
  EXPECT_EQ(tickAfter(0.02), NodeStatus::RUNNING);
  tree.haltTree();
}

}  // namespace
}  // namespace dronebee::testing
