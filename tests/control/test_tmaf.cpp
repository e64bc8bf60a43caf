// TMAF against hand-derived cases on an algebraic thrust plant a(k) = eta f(k-1) / m + g:
// steady state, per-step contraction, the alpha bound, jittered dt, anti-windup.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "control/tmaf.hpp"

namespace dronebee::control {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

struct AlgebraicPlant {
  double mass;
  double eta;  // N per thrust percent
  Eigen::Vector3d accel(const Eigen::Vector3d& force_percent) const { return eta * force_percent / mass + kGravity; }
};

ForceLimits unbounded() {
  return {-1e9, 1e9, 1.55};
}

TEST(Tmaf, SteadyStateThrustIsMassTimesAccelOverEfficiencyWithTheSameGains) {
  TmafParams params;
  params.alpha = 0.8;
  params.beta = 0.002;
  const Eigen::Vector3d a_des(0.3, -0.2, 0.8);
  for (double mass : {1.5, 3.4, 4.6}) {
    for (double eta : {0.6, 0.9, 1.3}) {
      TmafThrust tmaf(params);
      tmaf.reset(Eigen::Vector3d(0.0, 0.0, 40.0));
      const AlgebraicPlant plant{mass, eta};
      Eigen::Vector3d f = tmaf.force();
      for (int k = 0; k < 3000; ++k) f = tmaf.update({a_des, plant.accel(f), 0.01, false}).force;
      const Eigen::Vector3d expected = mass * (a_des - kGravity) / eta;
      EXPECT_NEAR((f - expected).norm(), 0.0, 1e-9) << "m=" << mass << " eta=" << eta;
    }
  }
}

TEST(Tmaf, ContractsPerStepByOneMinusAlphaEtaOverMassWithoutBeta) {
  const AlgebraicPlant plant{3.4, 0.7};
  TmafParams params;
  params.alpha = 2.0;
  params.beta = 0.0;
  params.limits = unbounded();
  TmafThrust tmaf(params);
  tmaf.reset(Eigen::Vector3d(0.0, 0.0, 20.0));
  const double rho = 1.0 - params.alpha * plant.eta / plant.mass;
  Eigen::Vector3d f = tmaf.force();
  double e_prev = (Eigen::Vector3d::Zero() - plant.accel(f)).z();
  for (int k = 0; k < 20; ++k) {
    f = tmaf.update({Eigen::Vector3d::Zero(), plant.accel(f), 0.01, false}).force;
    const double e = (Eigen::Vector3d::Zero() - plant.accel(f)).z();
    EXPECT_NEAR(e, rho * e_prev, 1e-9 * std::abs(e_prev) + 1e-12);
    e_prev = e;
  }
}

double errorAfter(double alpha, int steps) {
  const AlgebraicPlant plant{3.4, 0.7};
  TmafParams params;
  params.alpha = alpha;
  params.beta = 0.0;
  params.limits = unbounded();
  TmafThrust tmaf(params);
  tmaf.reset(Eigen::Vector3d(0.0, 0.0, 40.0));
  Eigen::Vector3d f = tmaf.force();
  for (int k = 0; k < steps; ++k) {
    f = tmaf.update({Eigen::Vector3d::Zero(), plant.accel(f), 0.01, false}).force;
  }
  return std::abs(plant.accel(f).z());
}

TEST(Tmaf, DivergesOnlyWhenAlphaExceedsTwoMassOverEta) {
  const double bound = 2.0 * 3.4 / 0.7;
  const double e0 = errorAfter(bound, 0);
  EXPECT_LT(errorAfter(0.95 * bound, 200), 1e-3 * e0);
  EXPECT_GT(errorAfter(1.05 * bound, 200), 1e3 * e0);
}

TEST(Tmaf, ConvergesWithJitteredLoopPeriodOnALaggedPlant) {
  // Thrust follows the command with a 30 ms first-order lag (motors), integrated exactly over
  // each uneven step of 5..15 ms.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(0.005, 0.015);
  const double mass = 3.4, eta = 0.7, tau = 0.03;
  TmafParams params;
  params.alpha = 0.6;
  params.beta = 0.005;
  TmafThrust tmaf(params);
  tmaf.reset(Eigen::Vector3d(0.0, 0.0, 35.0));
  Eigen::Vector3d thrust = tmaf.force();
  const Eigen::Vector3d a_des(0.0, 0.0, 0.5);
  for (int k = 0; k < 3000; ++k) {
    const double dt = jitter(rng);
    const Eigen::Vector3d a = eta * thrust / mass + kGravity;
    const Eigen::Vector3d f = tmaf.update({a_des, a, dt, false}).force;
    thrust = f + (thrust - f) * std::exp(-dt / tau);
  }
  EXPECT_NEAR(tmaf.force().z(), mass * (0.5 + 9.81) / eta, 1e-6);
}

TEST(Tmaf, StateStopsAtTheThrustLimitAndLeavesItAtOnce) {
  TmafParams params;
  TmafThrust tmaf(params);
  tmaf.reset(Eigen::Vector3d(0.0, 0.0, 50.0));
  AlgebraicPlant weak{3.4, 0.3};  // would need 111 % to hover
  Eigen::Vector3d f = tmaf.force();
  LimitedForce out;
  for (int k = 0; k < 1000; ++k) {
    out = tmaf.update({Eigen::Vector3d::Zero(), weak.accel(f), 0.01, false});
    f = out.force;
  }
  EXPECT_TRUE(out.thrust_high);
  EXPECT_DOUBLE_EQ(f.z(), 100.0);
  // Stronger again (a lighter load): hover needs 48.6 %. No wound-up integral to unwind first.
  const AlgebraicPlant strong{3.4, 0.7};
  int steps = 0;
  while (std::abs(strong.accel(f).z()) > 0.01 && steps < 1000) {
    f = tmaf.update({Eigen::Vector3d::Zero(), strong.accel(f), 0.01, false}).force;
    ++steps;
  }
  EXPECT_LT(steps, 80);  // ~53 by the contraction rate; a wound-up integrator needs thousands
}

TEST(Tmaf, DoesNotWindUpOnTheGround) {
  TmafParams params;
  TmafThrust tmaf(params);
  tmaf.reset(Eigen::Vector3d(0.0, 0.0, 45.0));
  for (int k = 0; k < 5000; ++k) {
    // Held on the ground: whatever the thrust, the measured acceleration is zero.
    tmaf.update({Eigen::Vector3d(1.0, -0.5, 1.0), Eigen::Vector3d::Zero(), 0.01, true});
  }
  EXPECT_DOUBLE_EQ(tmaf.force().x(), 0.0);
  EXPECT_DOUBLE_EQ(tmaf.force().y(), 0.0);
  EXPECT_DOUBLE_EQ(tmaf.force().z(), 45.0 + params.ground_headroom_percent);
}

TEST(Tmaf, StartsFromTheHoverEstimateAndHoldsOnAZeroStep) {
  TmafThrust tmaf(TmafParams{});
  tmaf.reset(Eigen::Vector3d(0.0, 0.0, 47.0));
  EXPECT_EQ(tmaf.force(), Eigen::Vector3d(0.0, 0.0, 47.0));
  const Eigen::Vector3d far(0.0, 0.0, 5.0);
  EXPECT_EQ(tmaf.update({far, Eigen::Vector3d::Zero(), 0.0, false}).force, tmaf.force());
  EXPECT_EQ(tmaf.update({far, Eigen::Vector3d::Constant(NAN), 0.01, false}).force, tmaf.force());
  EXPECT_STREQ(tmaf.name(), "TMAF");
}

}  // namespace
}  // namespace dronebee::control

namespace dronebee::control {
namespace {

TEST(Tmaf, BetaIsAProportionalTermThatTelescopesAwayPerAxis) {
  // Summed over steps, beta (e(k) - e(k-1)) / dt telescopes to beta (e(k) - e(first)) / dt: a
  // proportional feedback of e_a, measured from the first error (which has no predecessor).
  // Each axis uses its own gains.
  TmafParams params;
  params.alpha = 0.6;
  params.beta = 0.005;
  params.alpha_horizontal = 0.35;
  params.beta_horizontal = 0.05;
  params.limits = unbounded();
  TmafThrust tmaf(params);
  tmaf.reset(Eigen::Vector3d(0.0, 0.0, 30.0));
  const double dt = 0.01;
  const Eigen::Vector3d e(0.2, -0.1, 0.3);
  // No previous error on the first step: alpha only.
  tmaf.update({e, Eigen::Vector3d::Zero(), dt, false});
  EXPECT_NEAR(tmaf.force().x(), 0.35 * 0.2, 1e-12);
  EXPECT_NEAR(tmaf.force().z(), 30.0 + 0.6 * 0.3, 1e-12);
  // The error drops to zero: beta's term is -beta e / dt.
  tmaf.update({e, e, dt, false});
  EXPECT_NEAR(tmaf.force().x(), 0.35 * 0.2 - 0.05 * 0.2 / dt, 1e-12);
  EXPECT_NEAR(tmaf.force().y(), 0.35 * -0.1 - 0.05 * -0.1 / dt, 1e-12);
  EXPECT_NEAR(tmaf.force().z(), 30.0 + 0.6 * 0.3 - 0.005 * 0.3 / dt, 1e-12);
  // Back to the error for 5 steps, then zero again: the two jumps' beta terms cancel and only
  // alpha's sum over the 6 steps with an error remains (less the first drop).
  for (int k = 0; k < 5; ++k) tmaf.update({e, Eigen::Vector3d::Zero(), dt, false});
  tmaf.update({e, e, dt, false});
  EXPECT_NEAR(tmaf.force().x(), 0.35 * 0.2 * 6 - 0.05 * 0.2 / dt, 1e-9);
}

}  // namespace
}  // namespace dronebee::control
