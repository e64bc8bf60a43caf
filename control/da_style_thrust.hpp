#pragma once
// DA-style baseline: direct acceleration feedback in the form
//   F = m_hat (a_r - g) + K_a integral(a_r - a) dt,
// after Hamandi et al. (ICRA 2020) as the paper cites it. Marked "DA-style" everywhere because
// the paper's exact DA law was not available to check. Unlike TMAF it needs a mass and a thrust
// efficiency (N per %) model; with a wrong model only the integral can close the gap.
//
// Which model is the faithful one: m_hat is the vehicle as flown without payload (3.4 kg with
// the gripper), the thrust per percent comes from one hover calibration at full battery. That
// is what a practitioner of DA would know; the grasped apple and the battery's sag are what it
// does not. Note that with a calibrated thrust model m_hat cancels out of the feed-forward
// (F/eta = hover% (a_r - g)/g): what DA really needs is the hover thrust, and a stale one.
#include "control/force_limits.hpp"
#include "control/thrust_law.hpp"

namespace dronebee::control {

struct DaStyleParams {
  double mass_estimate = 3.4;                                  // kg, m_hat
  double newtons_per_percent = 0.7;                            // N/%, the thrust model at full battery
  double k_a = 20.0;                                           // kg/s: N per (m/s^2 s) of integrated acceleration error
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // m/s^2, world
  ForceLimits limits;
};

class DaStyleThrust final : public ThrustLaw {
 public:
  explicit DaStyleThrust(const DaStyleParams& params);

  /// Sets the integral so that a zero acceleration error gives `force_percent` (bumpless start).
  void reset(const Eigen::Vector3d& force_percent) override;
  LimitedForce update(const ThrustLawInput& input) override;
  const char* name() const override { return "DA-style"; }

  const Eigen::Vector3d& integral() const { return integral_; }

 private:
  Eigen::Vector3d feedForward(const Eigen::Vector3d& accel_reference) const;

  DaStyleParams params_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();  // m/s, integral of (a_r - a)
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();     // last output, thrust-percent units
};

}  // namespace dronebee::control
