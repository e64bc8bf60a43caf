// Lee's desired rotation, e_R and the DJI command conversion; the feasible-force projection.
#include <cmath>

#include <gtest/gtest.h>

#include "control/force_limits.hpp"
#include "control/lee_attitude.hpp"
#include "services/so3.hpp"

namespace dronebee::control {
namespace {

using services::degToRad;
using services::kPi;

void expectRotation(const Eigen::Matrix3d& r) {
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

TEST(LeeAttitude, HoverGivesTheHeadingRotation) {
  for (double yaw : {0.0, 0.7, -2.0}) {
    const DesiredRotation d = desiredRotation(Eigen::Vector3d(0, 0, 48.0), yaw);
    EXPECT_FALSE(d.singular);
    const Eigen::Matrix3d expected(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    EXPECT_NEAR((d.rotation - expected).norm(), 0.0, 1e-12);
    const services::AttitudeCommand cmd = toAttitudeCommand(d.rotation, 48.0, 5);
    EXPECT_NEAR(cmd.roll, 0.0, 1e-12);
    EXPECT_NEAR(cmd.pitch, 0.0, 1e-12);
    EXPECT_NEAR(cmd.yaw, yaw, 1e-12);
    EXPECT_EQ(cmd.yaw_mode, services::YawMode::kAngle);
    EXPECT_DOUBLE_EQ(cmd.thrust_percent, 48.0);
    EXPECT_EQ(cmd.stamp, 5);
  }
}

TEST(LeeAttitude, PureTiltForwardIsPositivePitchAndLeftIsNegativeRoll) {
  const double tilt = degToRad(20.0);
  // FLU: a positive pitch (about body y, left) turns the thrust axis toward +x (forward).
  const DesiredRotation fwd = desiredRotation(Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt)), 0.0);
  expectRotation(fwd.rotation);
  EXPECT_NEAR((fwd.rotation - Eigen::Matrix3d(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()))).norm(), 0.0, 1e-12);
  const Eigen::Vector3d rpy_fwd = rollPitchYaw(fwd.rotation);
  EXPECT_NEAR(rpy_fwd.x(), 0.0, 1e-12);
  EXPECT_NEAR(rpy_fwd.y(), tilt, 1e-12);
  // Thrust toward +y (left) needs a negative roll about body x.
  const DesiredRotation left = desiredRotation(Eigen::Vector3d(0.0, std::sin(tilt), std::cos(tilt)), 0.0);
  const Eigen::Vector3d rpy_left = rollPitchYaw(left.rotation);
  EXPECT_NEAR(rpy_left.x(), -tilt, 1e-12);
  EXPECT_NEAR(rpy_left.y(), 0.0, 1e-12);
  EXPECT_NEAR((left.rotation.col(2) - Eigen::Vector3d(0, std::sin(tilt), std::cos(tilt))).norm(), 0.0, 1e-12);
}

TEST(LeeAttitude, HundredEightyDegreeCases) {
  // Heading turned round: a yaw of pi is a proper rotation about z, and the command says +-pi.
  const DesiredRotation back = desiredRotation(Eigen::Vector3d(0, 0, 50.0), kPi);
  expectRotation(back.rotation);
  EXPECT_NEAR(back.rotation.col(0).x(), -1.0, 1e-12);
  EXPECT_NEAR(std::abs(rollPitchYaw(back.rotation).z()), kPi, 1e-12);
  // 180 degrees of attitude error: e_R cannot see it (it vanishes), Psi can (it is 2).
  EXPECT_NEAR(attitudeError(back.rotation, Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(attitudeErrorFunction(back.rotation, Eigen::Matrix3d::Identity()), 2.0, 1e-12);
  // A force pointing straight down: still a rotation, b3 down (the limits never ask for it).
  const DesiredRotation down = desiredRotation(Eigen::Vector3d(0, 0, -10.0), 0.3);
  expectRotation(down.rotation);
  EXPECT_NEAR(down.rotation(2, 2), -1.0, 1e-12);
  EXPECT_EQ(limitForce(Eigen::Vector3d(0, 0, -10.0), ForceLimits{}).force, Eigen::Vector3d::Zero());
}

TEST(LeeAttitude, SingularityGuardWhenThrustAxisMeetsTheHeading) {
  const Eigen::Vector3d b1_prev(0.0, 1.0, 0.0);
  const DesiredRotation d = desiredRotation(Eigen::Vector3d(1.0, 0.0, 0.0), 0.0, b1_prev);
  EXPECT_TRUE(d.singular);
  expectRotation(d.rotation);
  EXPECT_NEAR((d.rotation.col(2) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.rotation.col(0) - b1_prev).norm(), 0.0, 1e-12);
  // Zero force: level, not NaN.
  const DesiredRotation zero = desiredRotation(Eigen::Vector3d::Zero(), 0.4);
  EXPECT_TRUE(zero.rotation.allFinite());
  EXPECT_NEAR(zero.rotation(2, 2), 1.0, 1e-12);
}

TEST(LeeAttitude, AttitudeErrorSignFollowsTheBodyFrameRotation) {
  const Eigen::Matrix3d rd(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const double eps = 1e-3;
  for (int axis = 0; axis < 3; ++axis) {
    // Actual = desired turned by +eps about body axis `axis`: e_R is +eps along that axis.
    const Eigen::Matrix3d r = rd * Eigen::AngleAxisd(eps, Eigen::Vector3d::Unit(axis)).matrix();
    const Eigen::Vector3d e = attitudeError(rd, r);
    EXPECT_NEAR(e[axis], std::sin(eps), 1e-12);
    EXPECT_NEAR(e.norm(), std::sin(eps), 1e-12);
  }
  EXPECT_NEAR(attitudeError(rd, rd).norm(), 0.0, 1e-15);
}

TEST(ForceLimits, TiltLimitKeepsTheVerticalComponent) {
  const ForceLimits limits;  // 0..100 %, 35 deg
  const LimitedForce tilted = limitForce(Eigen::Vector3d(100.0, 0.0, 50.0), limits);
  EXPECT_TRUE(tilted.tilt);
  EXPECT_FALSE(tilted.thrust_high);
  EXPECT_DOUBLE_EQ(tilted.force.z(), 50.0);
  EXPECT_NEAR(tiltOf(tilted.force), limits.max_tilt, 1e-12);
}

TEST(ForceLimits, TotalThrustLimitShortensTheHorizontalPartFirst) {
  const ForceLimits limits;
  const LimitedForce high = limitForce(Eigen::Vector3d(0.0, 0.0, 120.0), limits);
  EXPECT_TRUE(high.thrust_high);
  EXPECT_EQ(high.force, Eigen::Vector3d(0.0, 0.0, 100.0));
  const LimitedForce both = limitForce(Eigen::Vector3d(60.0, 0.0, 90.0), limits);
  EXPECT_TRUE(both.thrust_high);
  EXPECT_FALSE(both.tilt);
  EXPECT_DOUBLE_EQ(both.force.z(), 90.0);
  EXPECT_NEAR(both.force.norm(), 100.0, 1e-9);
  const LimitedForce fine = limitForce(Eigen::Vector3d(10.0, -5.0, 50.0), limits);
  EXPECT_FALSE(fine.thrust_high || fine.thrust_low || fine.tilt);
  EXPECT_EQ(fine.force, Eigen::Vector3d(10.0, -5.0, 50.0));
}

}  // namespace
}  // namespace dronebee::control
