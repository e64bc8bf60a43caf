// The flight-control service in closed loop with a point-mass plant: arm / take off / land,
// per-axis servoing, "reached and stable" on the injected clock, saturation, refusals.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "control/flight_controller.hpp"
#include "tests/control/point_mass_plant.hpp"

namespace dronebee::control {
namespace {

using services::AxisSetpoint;
using services::FlightPhase;
using testing::PointMassPlant;

/// One control period of closed loop: the controller at 100 Hz, the plant at 1 kHz.
void controlPeriod(FlightController& controller, PointMassPlant& plant, bt::SimClock& clock) {
  const services::AttitudeCommand cmd = controller.update(plant.state());
  for (int i = 0; i < 10; ++i) plant.step(cmd, 0.001);
  clock.set(plant.stamp);
}

int periods(double seconds) {
  return static_cast<int>(std::lround(seconds * 100.0));
}

class FlightControllerLoop : public ::testing::Test {
 protected:
  FlightControllerLoop() : controller_(config(), clock_) {}

  static FlightControllerConfig config() {
    FlightControllerConfig c;
    c.tmaf.limits = c.limits;
    c.da_style.limits = c.limits;
    return c;
  }

  /// Runs `seconds` of closed loop: controller at 100 Hz, plant at 1 kHz.
  void run(double seconds) {
    for (int k = 0; k < periods(seconds); ++k) {
      controlPeriod(controller_, plant_, clock_);
      max_abs_y_ = std::max(max_abs_y_, std::abs(plant_.position.y()));
    }
  }

  void flyTo1m() {
    controller_.update(plant_.state());
    ASSERT_TRUE(controller_.arm());
    ASSERT_TRUE(controller_.takeOff(1.0));
    run(8.0);
    ASSERT_EQ(controller_.phase(), FlightPhase::kFlying);
  }

  bt::SimClock clock_;
  PointMassPlant plant_;
  FlightController controller_;
  double max_abs_y_ = 0.0;
};

TEST_F(FlightControllerLoop, ArmTakeOffHoverLandDisarm) {
  EXPECT_FALSE(controller_.arm());  // no state yet
  EXPECT_FALSE(controller_.takeOff(1.0));
  flyTo1m();
  EXPECT_NEAR(plant_.position.z(), 1.0, 0.02);
  EXPECT_FALSE(controller_.disarm());  // flying
  ASSERT_TRUE(controller_.land());
  run(8.0);
  EXPECT_EQ(controller_.phase(), FlightPhase::kIdle);
  EXPECT_NEAR(plant_.position.z(), 0.0, 1e-9);
  EXPECT_TRUE(controller_.disarm());
  EXPECT_EQ(controller_.phase(), FlightPhase::kDisarmed);
}

// After a long mission the pose source's altitude has drifted: the estimate says 8 cm up while the
// vehicle sits on the floor (ground_height is 5 cm). The stalled descent still ends the landing;
// before, Land ran into its timeout and the mission ended FAILURE (campaign seed 14).
TEST_F(FlightControllerLoop, LandsWhenTheAltitudeEstimateHasDriftedUp) {
  flyTo1m();
  ASSERT_TRUE(controller_.land());
  int steps = 0;
  for (; steps < 1500 && controller_.phase() == FlightPhase::kLanding; ++steps) {
    services::VehicleState drifted = plant_.state();
    drifted.pose.position.z() += 0.08;
    const services::AttitudeCommand cmd = controller_.update(drifted);
    for (int i = 0; i < 10; ++i) plant_.step(cmd, 0.001);
    clock_.set(plant_.stamp);
  }
  EXPECT_EQ(controller_.phase(), FlightPhase::kIdle);
  EXPECT_NEAR(plant_.position.z(), 0.0, 1e-9);
  // 1 m at 0.3 m/s, then the stall time: well before a 15 s budget.
  EXPECT_LT(steps, 800);
  EXPECT_GT(steps, 330);
}

TEST_F(FlightControllerLoop, ReachedAndStableUsesTheInjectedClock) {
  flyTo1m();
  const services::SetpointTolerance tol{0.05, 0.1, 0.05, 1.0};
  ASSERT_TRUE(controller_.goTo(Eigen::Vector3d(0.5, 0.0, 1.0), 0.0));
  EXPECT_FALSE(controller_.setpointReached(tol));
  run(0.5);
  EXPECT_FALSE(controller_.setpointReached(tol));  // still moving
  run(6.0);
  EXPECT_TRUE(controller_.setpointReached(tol));
  // A new setpoint at the same place: reached only once it has been held for hold_time again.
  ASSERT_TRUE(controller_.goTo(Eigen::Vector3d(0.5, 0.0, 1.0), 0.0));
  run(0.5);
  EXPECT_FALSE(controller_.setpointReached(tol));
  run(0.6);
  EXPECT_TRUE(controller_.setpointReached(tol));
  // The controller stops being stepped: time passes on the clock, nothing is "reached".
  clock_.advance(bt::fromSeconds(1.0));
  EXPECT_FALSE(controller_.setpointReached(tol));
}

TEST_F(FlightControllerLoop, GoToFliesAStraightLine) {
  flyTo1m();
  const Eigen::Vector3d start = plant_.position;
  const Eigen::Vector3d goal(1.5, -1.0, 1.3);
  ASSERT_TRUE(controller_.goTo(goal, 0.0));
  ASSERT_NE(controller_.activeTrajectory(), nullptr);
  const double line = controller_.activeTrajectory()->duration();
  // The reported setpoint is the goal, not the moving reference.
  EXPECT_DOUBLE_EQ(controller_.setpoint().x.position, 1.5);
  const Eigen::Vector3d u = (goal - start).normalized();
  double off_line = 0.0, speed = 0.0;
  double arrived = -1.0;
  const services::SetpointTolerance tol{0.05, 0.1, 0.05, 0.0};
  for (int k = 0; k < 600 && arrived < 0; ++k) {
    run(0.01);
    const Eigen::Vector3d d = plant_.position - start;
    off_line = std::max(off_line, (d - d.dot(u) * u).norm());
    speed = std::max(speed, plant_.velocity.head<2>().norm());
    if (controller_.setpointReached(tol)) arrived = 0.01 * (k + 1);
  }
  ASSERT_GT(arrived, 0.0);
  EXPECT_LT(off_line, 0.03);       // no dog-leg: the axes move together
  EXPECT_LE(speed, 1.5 * 1.05);    // the line's speed limit, tracked
  EXPECT_LT(arrived, line + 1.0);  // arrives within a second of the line's end

  // The same move as a step of the position setpoint (trajectory off): each axis saturates on
  // its own and the path bends (x has further to go than y).
  FlightControllerConfig step_config = config();
  step_config.trajectory.max_speed_horizontal = 0.0;
  bt::SimClock clock;
  PointMassPlant plant;
  FlightController step(step_config, clock);
  step.update(plant.state());
  ASSERT_TRUE(step.arm());
  ASSERT_TRUE(step.takeOff(1.0));
  auto fly = [&](double seconds) {
    for (int k = 0; k < periods(seconds); ++k) controlPeriod(step, plant, clock);
  };
  fly(8.0);
  const Eigen::Vector3d step_start = plant.position;
  ASSERT_TRUE(step.goTo(goal, 0.0));
  EXPECT_EQ(step.activeTrajectory(), nullptr);
  const Eigen::Vector3d w = (goal - step_start).normalized();
  double step_off_line = 0.0;
  for (int k = 0; k < 600; ++k) {
    fly(0.01);
    const Eigen::Vector3d d = plant.position - step_start;
    step_off_line = std::max(step_off_line, (d - d.dot(w) * w).norm());
  }
  EXPECT_GT(step_off_line, 3 * off_line);
}

TEST_F(FlightControllerLoop, AGoToNearTheRunningLinesGoalRetargetsItAndAFarOnePlansAnew) {
  flyTo1m();
  const Eigen::Vector3d start = plant_.position;
  ASSERT_TRUE(controller_.goTo(Eigen::Vector3d(0.9, 0.45, 1.2), 0.0));
  const double line = controller_.activeTrajectory()->duration();
  run(0.4);
  // 3 cm further (a firmer estimate of the same apple): the same line, its end moved.
  const Eigen::Vector3d moved(0.9, 0.48, 1.2);
  ASSERT_TRUE(controller_.goTo(moved, 0.0));
  ASSERT_NE(controller_.activeTrajectory(), nullptr);
  EXPECT_LT((controller_.activeTrajectory()->from() - start).norm(), 1e-3);
  EXPECT_TRUE(controller_.activeTrajectory()->to().isApprox(moved));
  EXPECT_DOUBLE_EQ(controller_.activeTrajectory()->duration(), line);
  EXPECT_DOUBLE_EQ(controller_.setpoint().y.position, 0.48);
  double overshoot = 0.0;
  for (int k = 0; k < 300; ++k) {
    run(0.01);
    overshoot = std::max(overshoot, plant_.position.x() - moved.x());
  }
  EXPECT_NEAR(plant_.position.x(), moved.x(), 0.02);
  EXPECT_NEAR(plant_.position.y(), moved.y(), 0.02);
  EXPECT_LT(overshoot, 0.03);

  // 1 m away is another place: a new line from where the vehicle is.
  ASSERT_TRUE(controller_.goTo(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0));
  ASSERT_NE(controller_.activeTrajectory(), nullptr);
  EXPECT_LT((controller_.activeTrajectory()->from() - plant_.position).norm(), 0.02);
}

TEST_F(FlightControllerLoop, AnotherCommandEndsTheLine) {
  flyTo1m();
  ASSERT_TRUE(controller_.goTo(Eigen::Vector3d(2.0, 0.0, 1.0), 0.0));
  run(0.6);
  ASSERT_NE(controller_.activeTrajectory(), nullptr);
  ASSERT_TRUE(controller_.holdPosition());
  EXPECT_EQ(controller_.activeTrajectory(), nullptr);
  const double held = controller_.setpoint().x.position;
  run(4.0);
  EXPECT_NEAR(plant_.position.x(), held, 0.15);  // it stops near where it was told to hold
}

TEST_F(FlightControllerLoop, PerAxisVelocityInXWhileHoldingYAndZ) {
  flyTo1m();
  services::FlightSetpoint sp;
  sp.x = AxisSetpoint::moveAt(0.3);
  sp.y = AxisSetpoint::holdAt(0.0);
  sp.z = AxisSetpoint::holdAt(1.0);
  sp.yaw = AxisSetpoint::holdAt(0.0);
  ASSERT_TRUE(controller_.setSetpoint(sp));
  max_abs_y_ = 0.0;
  run(4.0);
  EXPECT_NEAR(plant_.velocity.x(), 0.3, 0.01);
  EXPECT_LT(max_abs_y_, 0.01);
  EXPECT_NEAR(plant_.position.z(), 1.0, 0.01);
  const services::SetpointTolerance tol{0.05, 0.05, 0.05, 1.0};
  EXPECT_TRUE(controller_.setpointReached(tol));  // velocity target reached, y/z held
}

TEST_F(FlightControllerLoop, TmafAbsorbsAPayloadWithoutAModel) {
  flyTo1m();
  run(2.0);
  plant_.mass += 0.3;  // a 300 g apple; the controller is not told
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    run(0.01);
    worst = std::max(worst, std::abs(plant_.position.z() - 1.0));
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_NEAR(plant_.position.z(), 1.0, 0.005);
}

TEST_F(FlightControllerLoop, ReportsTiltSaturationUnderALargePush) {
  flyTo1m();
  EXPECT_EQ(controller_.saturation().tilt_saturated_steps, 0u);
  EXPECT_EQ(controller_.saturation().thrust_saturated_steps, 0u);
  plant_.external_force = Eigen::Vector3d(30.0, 0.0, 0.0);  // needs ~42 deg to resist
  run(2.0);
  EXPECT_TRUE(controller_.saturation().tilt);
  EXPECT_GT(controller_.saturation().tilt_saturated_steps, 0u);
  EXPECT_NEAR(controller_.saturation().tilt_angle, controller_.config().limits.max_tilt, 1e-9);
}

TEST_F(FlightControllerLoop, RefusesWhatItCannotDo) {
  controller_.update(plant_.state());
  EXPECT_FALSE(controller_.holdPosition());  // not flying
  ASSERT_TRUE(controller_.arm());
  EXPECT_FALSE(controller_.arm());
  EXPECT_FALSE(controller_.takeOff(-1.0));
  ASSERT_TRUE(controller_.takeOff(1.0));
  run(8.0);
  services::FlightSetpoint bad;
  bad.x = AxisSetpoint::holdAt(NAN);
  EXPECT_FALSE(controller_.setSetpoint(bad));
  EXPECT_FALSE(controller_.setSetpoint(bad).reason.empty());
}

}  // namespace
}  // namespace dronebee::control
