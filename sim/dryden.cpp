#include "sim/dryden.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::sim {

// With unit-intensity white noise n (E[n(t)n(s)] = delta(t - s)):
//  first order  x' = -x/tau + n               stationary var(x) = tau / 2,        y = x
//  second order x1' = x2, x2' = -x1/tau^2 - 2 x2/tau + n, y = x1 + sqrt(3) tau x2
//                stationary var(x1) = tau^3/4, var(x2) = tau/4, cov = 0
//                -> var(y) = tau^3/4 + 3 tau^2 tau/4 = tau^3.
// The output is normalised by sqrt(var(y)) and scaled by sigma.

DrydenTurbulence::DrydenTurbulence(const TurbulenceParams& params, std::uint64_t seed)
    : p_(params), rng_(seed, "dryden") {
  // Start in the stationary distribution so there is no spin-up transient.
  const double v = std::max(p_.min_airspeed, p_.mean_wind.norm());
  for (int a = 0; a < 3; ++a) {
    const double tau = p_.length_scale(a) / v;
    if (a == 0) {
      filters_[a].x(0) = std::sqrt(tau / 2.0) * rng_.gaussian();
    } else {
      filters_[a].x(0) = std::sqrt(tau * tau * tau / 4.0) * rng_.gaussian();
      filters_[a].x(1) = std::sqrt(tau / 4.0) * rng_.gaussian();
    }
  }
}

double DrydenTurbulence::output(int axis, const Filter& f, double tau) const {
  if (axis == 0) return f.x(0) / std::sqrt(tau / 2.0);
  return (f.x(0) + std::sqrt(3.0) * tau * f.x(1)) / std::sqrt(tau * tau * tau);
}

Eigen::Vector3d DrydenTurbulence::step(double dt, double airspeed) {
  if (!p_.enabled) return gust_;
  const double v = std::max(p_.min_airspeed, airspeed);
  const double sqrt_dt = std::sqrt(dt);
  for (int a = 0; a < 3; ++a) {
    const double tau = p_.length_scale(a) / v;
    Filter& f = filters_[a];
    const double n = rng_.gaussian() / sqrt_dt;  // white noise sample over dt
    if (a == 0) {
      f.x(0) += dt * (-f.x(0) / tau + n);
    } else {
      // Semi-implicit Euler: stable for dt << tau, which holds at 1 kHz for metre scale lengths.
      f.x(1) += dt * (-f.x(0) / (tau * tau) - 2.0 * f.x(1) / tau + n);
      f.x(0) += dt * f.x(1);
    }
    gust_(a) = p_.sigma(a) * output(a, f, tau);
  }
  return gust_;
}

}  // namespace dronebee::sim
