#pragma once
// Fixture of the leaf tests: NiceMocks of every service wired into a MissionServices bundle, the
// harvesting leaves registered on a factory that reads a SimClock the test advances (no sleeps),
// a recording service-call logger, and helpers to build a small tree from XML text and tick it.
// Defaults: flying, localization kOk at (0, 0, 1) heading +x, gripper open, everything else the
// mocks' zero values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "actions/timed_action.hpp"
#include "bt_core/factory.hpp"
#include "runtime/harvest_leaves.hpp"
#include "tests/mocks/mock_battery_monitor.hpp"
#include "tests/mocks/mock_flight_control.hpp"
#include "tests/mocks/mock_fruit_map.hpp"
#include "tests/mocks/mock_fruit_perception.hpp"
#include "tests/mocks/mock_gripper.hpp"
#include "tests/mocks/mock_kill_switch.hpp"
#include "tests/mocks/mock_localization.hpp"
#include "tests/mocks/mock_rig_search.hpp"
#include "tests/mocks/mock_service_call_logger.hpp"

namespace dronebee::testing {

using bt::NodeStatus;
using ::testing::_;
using ::testing::NiceMock;
using ::testing::Return;

inline services::LocalizationEstimate estimateAt(
    const Eigen::Vector3d& p, double yaw = 0.0,
    services::LocalizationHealth health = services::LocalizationHealth::kOk) {
  services::LocalizationEstimate e;
  e.state.pose.position = p;
  e.state.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  e.health = health;
  e.position_sigma = 0.02;
  return e;
}

inline services::GripperStatus gripAt(services::GripState state, double stroke = 0.0) {
  services::GripperStatus s;
  s.state = state;
  s.stroke = stroke;
  return s;
}

class LeafTest : public ::testing::Test {
 protected:
  LeafTest() {
    services.flight = &flight;
    services.localization = &localization;
    services.fruit_map = &fruit_map;
    services.perception = &perception;
    services.gripper = &gripper;
    services.kill_switch = &kill_switch;
    services.battery = &battery;
    services.search = &search;
    services.logger = &log;
    factory.setClock(clock);
    runtime::registerHarvestNodes(factory, services);
    ON_CALL(flight, phase()).WillByDefault(Return(services::FlightPhase::kFlying));
    ON_CALL(localization, estimate()).WillByDefault(Return(estimateAt({0.0, 0.0, 1.0})));
    ON_CALL(gripper, status()).WillByDefault(Return(gripAt(services::GripState::kOpen)));
  }

  static std::string wrap(const std::string& body) {
    return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">" + body + "</BehaviorTree></root>";
  }
  /// Builds a one-tree document around `body` (with the registered leaves).
  void build(const std::string& body) { tree = factory.createTreeFromText(wrap(body)); }
  NodeStatus tick() { return tree.tickOnce(); }
  /// Advances the clock by `seconds`, then ticks.
  NodeStatus tickAfter(double seconds) {
    clock->advance(bt::fromSeconds(seconds));
    return tree.tickOnce();
  }
  bt::TreeNode& node(const std::string& id) {
    auto nodes = tree.findNodesById(id);
    EXPECT_EQ(nodes.size(), 1u) << id;
    return *nodes.at(0);
  }
  std::string failureReason(const std::string& id) { return node(id).failureReason(); }

  NiceMock<mocks::MockFlightControl> flight;
  NiceMock<mocks::MockLocalization> localization;
  NiceMock<mocks::MockFruitMap> fruit_map;
  NiceMock<mocks::MockFruitPerception> perception;
  NiceMock<mocks::MockGripper> gripper;
  NiceMock<mocks::MockKillSwitch> kill_switch;
  NiceMock<mocks::MockBatteryMonitor> battery;
  NiceMock<mocks::MockRigSearch> search;
  mocks::RecordingServiceCallLogger log;
  services::MissionServices services;
  std::shared_ptr<bt::SimClock> clock = std::make_shared<bt::SimClock>();
  bt::BehaviorTreeFactory factory;
  bt::Tree tree;
};

}  // namespace dronebee::testing
