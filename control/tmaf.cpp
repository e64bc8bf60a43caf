#include "control/tmaf.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::control {

TmafThrust::TmafThrust(const TmafParams& params) : params_(params) {}

void TmafThrust::reset(const Eigen::Vector3d& force_percent) {
  force_ = limitForce(force_percent, params_.limits).force;
  hover_estimate_ = force_.z();
  previous_error_.reset();
}

LimitedForce TmafThrust::update(const ThrustLawInput& input) {
  if (!isUsable(input)) return {force_};  // hold the last thrust
  const Eigen::Vector3d error = input.accel_desired - input.accel_measured;
  const double alpha_h = params_.alpha_horizontal >= 0.0 ? params_.alpha_horizontal : params_.alpha;
  const double beta_h = params_.beta_horizontal >= 0.0 ? params_.beta_horizontal : params_.beta;
  const Eigen::Vector3d alpha(alpha_h, alpha_h, params_.alpha);
  const Eigen::Vector3d beta(beta_h, beta_h, params_.beta);
  Eigen::Vector3d step = alpha.cwiseProduct(error);
  if (previous_error_ && input.dt >= params_.min_dt) {
    step += beta.cwiseProduct(error - *previous_error_) / input.dt;
  }
  previous_error_ = error;

  Eigen::Vector3d next = force_ + step;
  if (input.on_ground) {
    // Ground reaction cancels horizontal force, so a horizontal error is not the thrust's doing:
    // integrating it would lift off already tilted.
    next.head<2>().setZero();
    next.z() = std::min(next.z(), hover_estimate_ + params_.ground_headroom_percent);
  }
  // Keeping the state itself feasible is the anti-windup of an incremental law: at a limit the
  // state stops at the limit and leaves it as soon as the error changes sign.
  LimitedForce limited = limitForce(next, params_.limits);  // not const: returned by move
  force_ = limited.force;
  return limited;
}

}  // namespace dronebee::control
