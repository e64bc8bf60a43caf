#pragma once
// One IMU propagation step of the error-state EKF: the nominal state by strapdown integration
// with the IMU sample held over the step, the covariance by the first-order error dynamics
//   dp' = dv,  dv' = -[R (a_m - b_a)]x dtheta - R dba,  dtheta' = -R dbg,  dba' = w_ba,
//   dbg' = w_bg  (world-frame attitude error, see ekf_state.hpp).
#include "estimation/ekf_config.hpp"
#include "estimation/ekf_state.hpp"

namespace dronebee::estimation {

/// Advances `point` to `stamp` using `point.held_imu` (already in the body frame) over the whole
/// step; a stamp not after the state's is a no-op.
void propagateTo(FilterPoint& point, bt::Nanoseconds stamp, const EkfConfig& config);

/// World-frame, gravity-free acceleration implied by an IMU sample and the state's bias.
Eigen::Vector3d worldAcceleration(const NominalState& x, const services::ImuSample& imu,
                                  const Eigen::Vector3d& gravity);

}  // namespace dronebee::estimation
