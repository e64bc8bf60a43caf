#pragma once
// TMAF, thrust microstepping via acceleration feedback (Kumar & Behera, RA-L 2024):
//   f*(k) = f*(k-1) + alpha e_a(k) + beta (e_a(k) - e_a(k-1)) / dt(k),   e_a = a* - a,
// applied to the world-frame force vector in thrust-percent units. The law never uses the mass,
// the thrust efficiency or gravity: it steps the thrust until the measured acceleration equals
// the desired one, so a grasped apple, a sagging battery or a steady push are absorbed alike.
//
// Stability (instant thrust response, beta = 0): with eta the thrust per percent (N/%) and m the
// mass, e_a(k+1) = (1 - alpha eta / m) e_a(k), so the error contracts per step iff
// 0 < alpha < 2 m / eta. alpha is per step, beta's derivative uses the explicit dt.
#include <optional>

#include "control/force_limits.hpp"
#include "control/thrust_law.hpp"

namespace dronebee::control {

struct TmafParams {
  double alpha = 0.5;   // %/(m/s^2) per step, vertical
  double beta = 0.002;  // % s/(m/s^2), vertical
  // Horizontal force acts through the autopilot's attitude loop (~0.2 s), far slower than the
  // rotors act on thrust (~35 ms), so the horizontal components need their own gains. Summed
  // over steps, beta's term is a proportional feedback of e_a with gain beta/dt: the law is PI
  // on the acceleration error with its zero at alpha/beta (rad/s), which, placed near the
  // attitude loop's bandwidth, gives the phase lead that the lag takes away. Negative: same as
  // vertical.
  double alpha_horizontal = -1.0;
  double beta_horizontal = -1.0;
  ForceLimits limits;
  /// On the ground the vertical state may exceed the hover estimate by at most this much (%):
  /// a vehicle held down (tether, gripper on the trellis) must not wind thrust up to 100 %.
  double ground_headroom_percent = 30.0;
  /// Steps shorter than this (s) skip the derivative term: dividing noise by ~0 is not feedback.
  double min_dt = 1e-4;
};

class TmafThrust final : public ThrustLaw {
 public:
  explicit TmafThrust(const TmafParams& params);

  void reset(const Eigen::Vector3d& force_percent) override;
  LimitedForce update(const ThrustLawInput& input) override;
  const char* name() const override { return "TMAF"; }

  const Eigen::Vector3d& force() const { return force_; }
  const TmafParams& params() const { return params_; }

 private:
  TmafParams params_;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  double hover_estimate_ = 0.0;
  std::optional<Eigen::Vector3d> previous_error_;
};

}  // namespace dronebee::control
