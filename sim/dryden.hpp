#pragma once
// Dryden-type turbulence (MIL-F-8785C spectral forms): longitudinal gust u through
// sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u/V) s), lateral and vertical (v, w) through
// sigma sqrt(L / (pi V)) (1 + sqrt(3) (L/V) s) / (1 + (L/V) s)^2, driven by white noise. Each filter
// is integrated at the physics rate and its output gain is set from the filter's stationary
// variance, so each component has exactly the configured RMS. V is the advection speed (mean wind
// or airspeed, floored at min_airspeed so a hovering vehicle still sees a finite time constant).
// Simplification, named: the components are in world axes (x along u), not wind axes.
#include <cstdint>

#include <Eigen/Core>

#include "sim/random.hpp"
#include "sim/world_params.hpp"

namespace dronebee::sim {

class DrydenTurbulence {
 public:
  DrydenTurbulence(const TurbulenceParams& params, std::uint64_t seed);
  /// Advances by dt at advection speed `airspeed` and returns the unit-intensity gust (m/s).
  Eigen::Vector3d step(double dt, double airspeed);
  Eigen::Vector3d gust() const { return gust_; }

 private:
  struct Filter {  // x' = A x + B n, y = C x (2 states; first-order uses one)
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
  };
  double output(int axis, const Filter& f, double tau) const;
  TurbulenceParams p_;
  Rng rng_;
  Filter filters_[3];
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
};

}  // namespace dronebee::sim
