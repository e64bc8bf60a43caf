// The DA-style baseline: model feed-forward plus integral of the acceleration error.
#include <gtest/gtest.h>

#include "control/da_style_thrust.hpp"

namespace dronebee::control {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

TEST(DaStyleThrust, ExactModelGivesHoverThrustAtZeroError) {
  DaStyleParams params;
  params.mass_estimate = 3.4;
  params.newtons_per_percent = 0.7;
  DaStyleThrust da(params);
  da.reset(Eigen::Vector3d(0.0, 0.0, 3.4 * 9.81 / 0.7));
  const Eigen::Vector3d f = da.update({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.01, false}).force;
  EXPECT_NEAR(f.z(), 3.4 * 9.81 / 0.7, 1e-9);
  EXPECT_NEAR(da.integral().norm(), 0.0, 1e-12);
  EXPECT_STREQ(da.name(), "DA-style");
}

TEST(DaStyleThrust, IntegralClosesAWrongMassModel) {
  DaStyleParams params;
  params.mass_estimate = 2.5;  // the real vehicle is 3.4 kg
  params.newtons_per_percent = 0.7;
  params.k_a = 2.0;
  DaStyleThrust da(params);
  da.reset(Eigen::Vector3d(0.0, 0.0, 35.0));
  const double mass = 3.4, eta = 0.7;
  Eigen::Vector3d f = Eigen::Vector3d(0.0, 0.0, 35.0);
  const Eigen::Vector3d a_des(0.0, 0.0, 0.4);
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d a = eta * f / mass + kGravity;
    f = da.update({a_des, a, 0.01, false}).force;
  }
  EXPECT_NEAR(f.z(), mass * (0.4 + 9.81) / eta, 1e-6);
}

TEST(DaStyleThrust, IntegralFreezesAtTheLimitAndOnTheGround) {
  DaStyleParams params;
  params.newtons_per_percent = 0.2;  // too weak: 100 % is 20 N, the vehicle weighs 33 N
  DaStyleThrust da(params);
  da.reset(Eigen::Vector3d(0.0, 0.0, 100.0));
  const Eigen::Vector3d before = da.integral();
  LimitedForce out;
  for (int k = 0; k < 1000; ++k) {
    out = da.update({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -3.0), 0.01, false});
  }
  EXPECT_TRUE(out.thrust_high);
  EXPECT_NEAR((da.integral() - before).norm(), 0.0, 1e-12);

  DaStyleThrust ground(DaStyleParams{});
  ground.reset(Eigen::Vector3d(0.0, 0.0, 40.0));
  const Eigen::Vector3d held = ground.integral();
  for (int k = 0; k < 100; ++k) {
    out = ground.update({Eigen::Vector3d(1, 0, 1), Eigen::Vector3d::Zero(), 0.01, true});
  }
  EXPECT_EQ(ground.integral(), held);
  EXPECT_DOUBLE_EQ(out.force.x(), 0.0);
}

}  // namespace
}  // namespace dronebee::control
