// The per-axis outer loop: position and velocity modes, feed-forward, bumpless switching, yaw.
#include <cmath>

#include <gtest/gtest.h>

#include "control/axis_controller.hpp"

namespace dronebee::control {
namespace {

using services::AxisMode;
using services::AxisSetpoint;

TEST(AxisController, PositionModeIsACascadeWithVelocityLimit) {
  AxisController axis(AxisGains{1.2, 2.5, 1.0, 0.5});
  EXPECT_NEAR(axis.update(AxisSetpoint::holdAt(0.5), 0.0, 0.1, 0.01), 2.5 * (0.6 - 0.1), 1e-12);
  AxisController far(AxisGains{1.2, 2.5, 1.0, 0.5});
  EXPECT_NEAR(far.update(AxisSetpoint::holdAt(10.0), 0.0, 0.0, 0.01), 2.5 * 1.0, 1e-12);
}

TEST(AxisController, VelocityModeTracksVelocityWithFeedForward) {
  AxisController axis(AxisGains{1.2, 2.5, 1.0, 0.5});
  AxisSetpoint sp = AxisSetpoint::moveAt(0.5);
  sp.acceleration = 0.2;
  sp.position = 99.0;  // ignored in velocity mode
  EXPECT_NEAR(axis.update(sp, 3.0, 0.3, 0.01), 0.2 + 2.5 * 0.2, 1e-12);
}

TEST(AxisController, SwitchingModesIsBumplessAndTheBumpBleedsOff) {
  const AxisGains gains{1.2, 2.5, 1.0, 0.5};
  AxisController axis(gains);
  double p = 0.0;
  const double v = 0.4;
  double a = 0.0;
  for (int k = 0; k < 50; ++k, p += v * 0.01) a = axis.update(AxisSetpoint::moveAt(0.4), p, v, 0.01);
  EXPECT_NEAR(a, 0.0, 1e-12);
  // Switch to holding a point 0.3 m ahead: plain position mode would jump to kv (kp 0.3 - v).
  const double jump = gains.kv * (gains.kp * 0.3 - v);
  ASSERT_GT(std::abs(jump), 0.1);
  const AxisSetpoint hold = AxisSetpoint::holdAt(p + 0.3);
  const double a_switch = axis.update(hold, p, v, 0.01);
  EXPECT_NEAR(a_switch, 0.0, 1e-12);
  // Back to velocity mode at once: still no jump.
  EXPECT_NEAR(axis.update(AxisSetpoint::moveAt(0.4), p, v, 0.01), 0.0, 1e-12);
  // In position mode for 5 tau the offset decays to exp(-5) of the jump.
  axis.update(hold, p, v, 0.01);
  double a_late = 0.0;
  for (int k = 0; k < 250; ++k) a_late = axis.update(hold, p, v, 0.01);
  EXPECT_NEAR(a_late, jump, std::abs(jump) * 0.01);
}

TEST(YawReference, VelocityModeIntegratesFromTheHeldAngleWithinTheRateLimit) {
  YawReference yaw(1.0);
  yaw.reset(0.5);
  EXPECT_DOUBLE_EQ(yaw.update(AxisSetpoint::moveAt(0.2), 0.5), 0.6);
  EXPECT_DOUBLE_EQ(yaw.update(AxisSetpoint::moveAt(5.0), 0.1), 0.7);  // clipped to 1 rad/s
  EXPECT_DOUBLE_EQ(yaw.update(AxisSetpoint::holdAt(-0.3), 0.1), -0.3);
  yaw.reset(3.1);
  EXPECT_LT(yaw.update(AxisSetpoint::moveAt(1.0), 0.1), -3.0);  // wrapped through pi
}

}  // namespace
}  // namespace dronebee::control
