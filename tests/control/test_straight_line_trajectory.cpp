// The rest-to-rest straight line goTo() flies: ends, bounds, continuity, the short-line and the
// started-while-moving cases. Numerical derivatives of the sampled position check that velocity
// and acceleration are the position's own (what the outer loop feeds forward).
#include <cmath>

#include <gtest/gtest.h>

#include "control/straight_line_trajectory.hpp"

namespace dronebee::control {
namespace {

TrajectoryLimits limits() {
  TrajectoryLimits l;
  l.max_speed_horizontal = 1.5;
  l.max_speed_vertical = 0.7;
  l.max_accel_horizontal = 2.5;
  l.max_accel_vertical = 1.5;
  return l;
}

/// Largest horizontal / vertical speed and acceleration over the trajectory, and the largest
/// mismatch between the sampled velocity (acceleration) and the derivative of the position
/// (velocity).
struct Scan {
  double speed_h = 0, speed_v = 0, accel_h = 0, accel_v = 0, velocity_mismatch = 0, accel_mismatch = 0;
};

Scan scan(const StraightLineTrajectory& t) {
  Scan s;
  const double h = 1e-4;
  for (double x = 0.0; x <= t.duration(); x += 0.005) {
    const TrajectorySample a = t.at(x);
    s.speed_h = std::max(s.speed_h, a.velocity.head<2>().norm());
    s.speed_v = std::max(s.speed_v, std::abs(a.velocity.z()));
    s.accel_h = std::max(s.accel_h, a.acceleration.head<2>().norm());
    s.accel_v = std::max(s.accel_v, std::abs(a.acceleration.z()));
    if (x > h && x < t.duration() - h) {
      const Eigen::Vector3d dp = (t.at(x + h).position - t.at(x - h).position) / (2 * h);
      const Eigen::Vector3d dv = (t.at(x + h).velocity - t.at(x - h).velocity) / (2 * h);
      s.velocity_mismatch = std::max(s.velocity_mismatch, (dp - a.velocity).norm());
      s.accel_mismatch = std::max(s.accel_mismatch, (dv - a.acceleration).norm());
    }
  }
  return s;
}

TEST(StraightLineTrajectory, LongLineStartsAndEndsAtRestWithinTheLimits) {
  const Eigen::Vector3d from(0.9, 0.3, 1.3), to(-0.84, -1.5, 0.9);
  const StraightLineTrajectory t(from, to, limits());
  EXPECT_TRUE(t.at(0.0).position.isApprox(from));
  EXPECT_NEAR(t.at(0.0).velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.at(0.0).acceleration.norm(), 0.0, 1e-12);
  EXPECT_TRUE(t.at(t.duration()).position.isApprox(to));
  EXPECT_NEAR(t.at(t.duration() - 1e-6).velocity.norm(), 0.0, 1e-5);
  EXPECT_TRUE(t.at(t.duration() + 5.0).position.isApprox(to));  // holds the goal after

  const Scan s = scan(t);
  EXPECT_NEAR(s.speed_h, 1.5, 0.01);  // 2.5 m is long enough to cruise
  EXPECT_LE(s.speed_v, 0.7 + 1e-9);
  EXPECT_LE(s.accel_h, 2.5 + 1e-9);
  EXPECT_GT(s.accel_h, 2.4);
  EXPECT_LE(s.accel_v, 1.5 + 1e-9);
  EXPECT_LT(s.velocity_mismatch, 1e-3);
  EXPECT_LT(s.accel_mismatch, 1e-2);
  // Duration: two ramps of pi V / (2 A) plus the cruise, (D - pi V^2 / (2 A)) / V.
  // Along the line the horizontal limits bind: V = 1.5 / h, A = 2.5 / h, h = |u_xy|.
  const double d = (to - from).norm(), h = (to - from).head<2>().norm() / d, v = 1.5 / h, a = 2.5 / h;
  EXPECT_NEAR(t.duration(), 2 * M_PI * v / (2 * a) + (d - M_PI * v * v / (2 * a)) / v, 1e-9);
}

TEST(StraightLineTrajectory, StaysOnTheLine) {
  const Eigen::Vector3d from(0, 0, 1), to(1, 0.5, 1.2);
  const StraightLineTrajectory t(from, to, limits());
  const Eigen::Vector3d u = (to - from).normalized();
  for (double x = 0.0; x <= t.duration(); x += 0.05) {
    const Eigen::Vector3d off = t.at(x).position - from;
    EXPECT_LT((off - off.dot(u) * u).norm(), 1e-9) << "at " << x;
  }
}

TEST(StraightLineTrajectory, ShortLinePeaksBelowTheSpeedLimit) {
  const StraightLineTrajectory t(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.2, 0, 1), limits());
  EXPECT_NEAR(t.peakSpeed(), std::sqrt(2 * 2.5 * 0.2 / M_PI), 1e-9);
  EXPECT_LT(t.peakSpeed(), 1.5);
  EXPECT_NEAR(scan(t).accel_h, 2.5, 0.02);
  EXPECT_TRUE(t.at(t.duration()).position.isApprox(Eigen::Vector3d(0.2, 0, 1)));
}

TEST(StraightLineTrajectory, VerticalLimitsBindOnAClimb) {
  const StraightLineTrajectory t(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(0.1, 0, 2.5), limits());
  const Scan s = scan(t);
  EXPECT_NEAR(s.speed_v, 0.7, 0.01);
  EXPECT_LE(s.accel_v, 1.5 + 1e-9);
}

TEST(StraightLineTrajectory, NullLineStaysPut) {
  const Eigen::Vector3d p(0.3, -0.2, 1.0);
  const StraightLineTrajectory t(p, p, limits());
  EXPECT_DOUBLE_EQ(t.duration(), 0.0);
  EXPECT_TRUE(t.at(0.5).position.isApprox(p));
}

TEST(StraightLineTrajectory, StartedWhileMovingKeepsTheVelocityAndStillEndsAtTheGoal) {
  const Eigen::Vector3d from(0.8, 0, 1.1), to(-0.84, -1.5, 0.9), v0(-0.6, 0.2, 0.0);
  const StraightLineTrajectory t(from, to, limits(), v0);
  EXPECT_TRUE(t.at(0.0).position.isApprox(from));
  EXPECT_TRUE(t.at(0.0).velocity.isApprox(v0, 1e-9));  // no step in the reference velocity
  EXPECT_NEAR(t.at(0.0).acceleration.norm(), 0.0, 1e-9);
  EXPECT_TRUE(t.at(t.duration()).position.isApprox(to));
  EXPECT_NEAR(t.at(t.duration() - 1e-6).velocity.norm(), 0.0, 1e-4);
  const Scan s = scan(t);
  EXPECT_LT(s.velocity_mismatch, 1e-3);
  EXPECT_LT(s.accel_mismatch, 1e-2);
}

TEST(StraightLineTrajectory, StartedWhileMovingToWhereItIsComesBackToRest) {
  const Eigen::Vector3d p(0, 0, 1), v0(0.5, 0, 0);
  const StraightLineTrajectory t(p, p, limits(), v0);
  EXPECT_GT(t.duration(), 0.0);
  EXPECT_TRUE(t.at(t.duration()).position.isApprox(p));
  double furthest = 0.0;
  for (double x = 0.0; x <= t.duration(); x += 0.01) furthest = std::max(furthest, t.at(x).position.x());
  EXPECT_GT(furthest, 0.01);  // it overshoots a little, as a moving vehicle must
  EXPECT_LT(furthest, 0.2);
}

TEST(StraightLineTrajectory, RetargetedMidLineKeepsItsTimingAndEndsAtTheNewGoalSmoothly) {
  const Eigen::Vector3d from(0.0, 0.0, 1.0), to(0.89, 0.45, 1.24), moved(0.89, 0.48, 1.24);
  StraightLineTrajectory t(from, to, limits());
  const StraightLineTrajectory original = t;
  const double now = 0.44;  // the apple's estimate firms up while the vehicle accelerates
  const TrajectorySample before = t.at(now);
  t.retarget(moved, now, limits());
  EXPECT_TRUE(t.to().isApprox(moved));
  EXPECT_TRUE(t.from().isApprox(from));
  EXPECT_DOUBLE_EQ(t.duration(), original.duration());  // 3 cm fit in the second the line has left
  // No step at the switch: position, velocity and acceleration carry on.
  EXPECT_TRUE(t.at(now).position.isApprox(before.position, 1e-12));
  EXPECT_TRUE(t.at(now).velocity.isApprox(before.velocity, 1e-12));
  EXPECT_TRUE(t.at(now).acceleration.isApprox(before.acceleration, 1e-12));
  EXPECT_TRUE(t.at(t.duration()).position.isApprox(moved));
  EXPECT_NEAR(t.at(t.duration() - 1e-6).velocity.norm(), 0.0, 1e-4);
  const Scan s = scan(t);
  EXPECT_LT(s.velocity_mismatch, 1e-3);
  EXPECT_LT(s.accel_mismatch, 1e-2);
  EXPECT_LE(s.accel_h, 2.5 * 1.1);  // the shift adds little to the line's own acceleration
}

TEST(StraightLineTrajectory, RetargetedNearItsEndTakesTheTimeTheShiftNeeds) {
  const Eigen::Vector3d from(0.0, 0.0, 1.0), to(1.0, 0.0, 1.0), moved(1.0, 0.1, 1.0);
  StraightLineTrajectory t(from, to, limits());
  const double end = t.duration();
  t.retarget(moved, end + 1.0, limits());  // at rest on the goal already
  // A 10 cm cycloidal step peaking at a quarter of 2.5 m/s^2 takes sqrt(2 pi 0.1 / 0.625) = 1.0 s.
  EXPECT_NEAR(t.duration(), end + 1.0 + std::sqrt(2 * M_PI * 0.1 / 0.625), 1e-9);
  EXPECT_TRUE(t.at(end + 1.0).position.isApprox(to));
  EXPECT_TRUE(t.at(t.duration()).position.isApprox(moved));
  const Scan s = scan(t);
  EXPECT_LE(s.accel_h, 2.5 + 1e-9);
  double shift_accel = 0.0;
  for (double x = end + 1.0; x <= t.duration(); x += 0.005)
    shift_accel = std::max(shift_accel, t.at(x).acceleration.norm());
  EXPECT_NEAR(shift_accel, 0.25 * 2.5, 0.01);
}

TEST(StraightLineTrajectory, ZeroLimitsMeanNoLine) {
  TrajectoryLimits off = limits();
  off.max_speed_horizontal = 0.0;
  EXPECT_FALSE(off.enabled());
  const StraightLineTrajectory t(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1), off);
  EXPECT_DOUBLE_EQ(t.duration(), 0.0);
}

}  // namespace
}  // namespace dronebee::control
