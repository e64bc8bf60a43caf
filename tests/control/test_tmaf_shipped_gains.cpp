// TMAF with the gains as shipped (configs/control/flight_controller.yaml: separate horizontal
// alpha_h, beta_h): the steady state m (a* - g) / eta on every axis for several masses and
// thrust efficiencies without retuning, on a lagged plant with jittered loop periods; and the
// per-step contraction and divergence bound of the horizontal gains, which test_tmaf.cpp checks
// for the vertical ones.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "control/flight_controller_config.hpp"
#include "control/tmaf.hpp"

namespace dronebee::control {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

TmafParams shippedGains() {
  return loadFlightControllerConfig(DRONEBEE_SOURCE_DIR "/configs/control/flight_controller.yaml").tmaf;
}

TEST(TmafShippedGains, SteadyStateOnEveryAxisForSeveralMassesAndEfficiencies) {
  const TmafParams params = shippedGains();
  ASSERT_NE(params.alpha_horizontal, params.alpha);  // the shipped file does separate them
  const Eigen::Vector3d a_des(0.4, -0.3, 0.5);
  const double tau = 0.035;  // rotor spin-up, configs/vehicle/drone_bee.yaml
  // 2.5 kg airframe alone, 3.4 kg with the gripper, 3.75 kg with an apple; eta from a sagging
  // battery (0.45 N/%) to a fresh one with headroom (0.9 N/%).
  for (double mass : {2.5, 3.4, 3.75}) {
    for (double eta : {0.45, 0.667, 0.9}) {
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> jitter(0.007, 0.013);
      TmafThrust tmaf(params);
      tmaf.reset(Eigen::Vector3d(0.0, 0.0, 50.0));
      Eigen::Vector3d thrust = tmaf.force();
      for (int k = 0; k < 4000; ++k) {
        const double dt = jitter(rng);
        const Eigen::Vector3d a = eta * thrust / mass + kGravity;
        const Eigen::Vector3d f = tmaf.update({a_des, a, dt, false}).force;
        thrust = f + (thrust - f) * std::exp(-dt / tau);
      }
      const Eigen::Vector3d expected = mass * (a_des - kGravity) / eta;
      EXPECT_NEAR((tmaf.force() - expected).norm(), 0.0, 1e-6 * expected.norm()) << "m=" << mass << " eta=" << eta;
    }
  }
}

struct AlgebraicPlant {
  double mass;
  double eta;
  Eigen::Vector3d accel(const Eigen::Vector3d& f) const { return eta * f / mass + kGravity; }
};

TEST(TmafShippedGains, HorizontalErrorContractsPerStepByOneMinusAlphaHEtaOverMass) {
  TmafParams params = shippedGains();
  params.beta_horizontal = 0.0;
  params.beta = 0.0;
  const AlgebraicPlant plant{3.4, 0.667};
  TmafThrust tmaf(params);
  tmaf.reset(Eigen::Vector3d(0.0, 0.0, plant.mass * 9.81 / plant.eta));
  const Eigen::Vector3d a_des(0.8, -0.5, 0.0);
  const double rho = 1.0 - params.alpha_horizontal * plant.eta / plant.mass;
  Eigen::Vector3d f = tmaf.force();
  Eigen::Vector3d e_prev = a_des - plant.accel(f);
  for (int k = 0; k < 30; ++k) {
    f = tmaf.update({a_des, plant.accel(f), 0.01, false}).force;
    const Eigen::Vector3d e = a_des - plant.accel(f);
    EXPECT_NEAR(e.x(), rho * e_prev.x(), 1e-9);
    EXPECT_NEAR(e.y(), rho * e_prev.y(), 1e-9);
    e_prev = e;
  }
}

TEST(TmafShippedGains, HorizontalAlphaDivergesOnlyAboveTwoMassOverEta) {
  const AlgebraicPlant plant{3.4, 0.667};
  const double bound = 2.0 * plant.mass / plant.eta;
  const auto error_after = [&](double alpha_h) {
    TmafParams params = shippedGains();
    params.alpha_horizontal = alpha_h;
    params.beta_horizontal = 0.0;
    params.beta = 0.0;
    params.limits = {-1e9, 1e9, 1.55};  // tilt up to 89 deg: the linear law until it rails
    TmafThrust tmaf(params);
    tmaf.reset(Eigen::Vector3d(0.0, 0.0, plant.mass * 9.81 / plant.eta));
    const Eigen::Vector3d a_des(0.5, 0.0, 0.0);
    Eigen::Vector3d f = tmaf.force();
    for (int k = 0; k < 200; ++k) f = tmaf.update({a_des, plant.accel(f), 0.01, false}).force;
    return std::abs(a_des.x() - plant.accel(f).x());
  };
  EXPECT_LT(error_after(0.95 * bound), 1e-3 * 0.5);
  // |1 - alpha_h eta / m| = 1.1 per step: the error grows until the force rails at the 89 deg
  // tilt (about 900 times the first error), where the linear law ends.
  EXPECT_GT(error_after(1.05 * bound), 1e2 * 0.5);
}

}  // namespace
}  // namespace dronebee::control
