// The harvesting conditions on mocked services: SUCCESS and FAILURE of each (they are synchronous:
// no timeout, nothing to halt), as leaves of small trees on a SimClock.
#include "tests/mocks/leaf_test_fixture.hpp"

namespace dronebee::testing {
namespace {

using services::FruitState;
using services::GripState;
using services::LocalizationHealth;
using ::testing::AllOf;
using ::testing::Field;

class Conditions : public LeafTest {
 protected:
  NodeStatus once(const std::string& xml) {
    build(xml);
    return tick();
  }
};

services::FruitInstance fruitAt(const Eigen::Vector3d& p, FruitState state = FruitState::kTargeted) {
  services::FruitInstance f;
  f.id = 2;
  f.position = p;
  f.state = state;
  f.confirmed = true;
  return f;
}

TEST_F(Conditions, IsHoverStableAsksTheControllerWithTheToleranceAndStableTime) {
  EXPECT_CALL(flight, setpointReached(AllOf(Field(&services::SetpointTolerance::position, 0.03),
                                            Field(&services::SetpointTolerance::hold_time, 2.0))))
      .WillOnce(Return(true))
      .WillOnce(Return(false));
  EXPECT_EQ(once("<IsHoverStable tolerance=\"0.03\" stable_time=\"2\"/>"), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
}

TEST_F(Conditions, HasTargetWhileTheMapStillHasTheAppleUnfinished) {
  EXPECT_CALL(fruit_map, instance(2))
      .WillOnce(Return(fruitAt({1, 0, 1})))
      .WillOnce(Return(fruitAt({1, 0, 1}, FruitState::kDelivered)))
      .WillOnce(Return(std::nullopt));
  EXPECT_EQ(once("<HasTarget target=\"2\"/>"), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_EQ(once("<HasTarget target=\"{target}\"/>"), NodeStatus::FAILURE);  // unset key
}

TEST_F(Conditions, TargetReachedComparesTheJawNotTheAirframeWithTheApple) {
  const services::VehicleGeometry g;
  const Eigen::Vector3d jaw = g.jawInWorld({0, 0, 1}, Eigen::Quaterniond::Identity());
  EXPECT_CALL(fruit_map, instance(2))
      .WillOnce(Return(fruitAt(jaw + Eigen::Vector3d(0.015, 0, -0.015))))
      .WillOnce(Return(fruitAt(jaw + Eigen::Vector3d(0, 0.03, 0))))
      .WillOnce(Return(fruitAt({0, 0, 1})));  // at the airframe: far from the jaw
  EXPECT_EQ(once("<TargetReached target=\"2\" tolerance=\"0.02\"/>"), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
}

TEST_F(Conditions, TargetReachedHonoursTheStandoffAndFailsOnABadEstimate) {
  const services::VehicleGeometry g;
  const Eigen::Vector3d jaw = g.jawInWorld({0, 0, 1}, Eigen::Quaterniond::Identity());
  ON_CALL(fruit_map, instance(2)).WillByDefault(Return(fruitAt(jaw + Eigen::Vector3d(0.10, 0, 0))));
  EXPECT_EQ(once("<TargetReached target=\"2\" standoff=\"0.1\"/>"), NodeStatus::SUCCESS);
  ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0, 0, 1}, 0.0, LocalizationHealth::kStale)));
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
}

TEST_F(Conditions, IsGraspedOnlyWhileHolding) {
  EXPECT_CALL(gripper, status())
      .WillOnce(Return(gripAt(GripState::kHolding, 0.06)))
      .WillOnce(Return(gripAt(GripState::kClosedEmpty, 0.1)))
      .WillOnce(Return(gripAt(GripState::kOpen)));
  EXPECT_EQ(once("<IsGrasped/>"), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
}

TEST_F(Conditions, BatteryAboveComparesTheStateOfChargeInPercent) {
  services::BatteryState b;
  b.state_of_charge = 0.30;
  services::BatteryState low = b;
  low.state_of_charge = 0.24;
  EXPECT_CALL(battery, battery()).WillOnce(Return(b)).WillOnce(Return(low));
  EXPECT_EQ(once("<BatteryAbove percent=\"25\"/>"), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
}

TEST_F(Conditions, KillSwitchReleasedUntilPressed) {
  EXPECT_CALL(kill_switch, pressed()).WillOnce(Return(false)).WillOnce(Return(true));
  EXPECT_EQ(once("<KillSwitchReleased/>"), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
}

TEST_F(Conditions, LocalizationHealthyNeedsOkAndASmallSigma) {
  auto wide = estimateAt({0, 0, 1});
  wide.position_sigma = 0.8;
  EXPECT_CALL(localization, estimate())
      .WillOnce(Return(estimateAt({0, 0, 1})))
      .WillOnce(Return(estimateAt({0, 0, 1}, 0.0, LocalizationHealth::kStale)))
      .WillOnce(Return(estimateAt({0, 0, 1}, 0.0, LocalizationHealth::kUninitialized)))
      .WillOnce(Return(wide));
  EXPECT_EQ(once("<LocalizationHealthy/>"), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
}

TEST_F(Conditions, LocalizationHealthyRidesOutAShortLossWithinItsGrace) {
  EXPECT_CALL(localization, estimate())
      .WillOnce(Return(estimateAt({0, 0, 1})))
      .WillOnce(Return(estimateAt({0, 0, 1}, 0.0, LocalizationHealth::kStale)))      // t = 0.5: loss begins
      .WillOnce(Return(estimateAt({0, 0, 1}, 0.0, LocalizationHealth::kStale)))      // 0.4 s into it
      .WillOnce(Return(estimateAt({0, 0, 1})))                                       // recovered
      .WillOnce(Return(estimateAt({0, 0, 1}, 0.0, LocalizationHealth::kStale)))      // a new loss
      .WillOnce(Return(estimateAt({0, 0, 1}, 0.0, LocalizationHealth::kDiverged)));  // 1.0 s in
  EXPECT_EQ(once("<LocalizationHealthy grace=\"1.0\"/>"), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.5), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.4), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(0.1), NodeStatus::SUCCESS);
  EXPECT_EQ(tickAfter(1.0), NodeStatus::FAILURE);
}

TEST_F(Conditions, AGuardFailingHaltsARunningActionWhichHoldsPosition) {
  // The mission's shape: a reactive guard over a motion leaf.
  EXPECT_CALL(kill_switch, pressed()).WillOnce(Return(false)).WillOnce(Return(true));
  EXPECT_CALL(flight, holdPosition()).Times(1);
  build("<ReactiveSequence><KillSwitchReleased/><Hover/></ReactiveSequence>");
  EXPECT_EQ(tick(), NodeStatus::RUNNING);
  EXPECT_EQ(tickAfter(0.02), NodeStatus::FAILURE);
}

}  // namespace
}  // namespace dronebee::testing
