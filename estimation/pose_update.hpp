#pragma once
// The 6-DoF pose measurement update of the error-state EKF, with chi-square gating, and the
// change of a sensor's pose (a camera's, from SLAM) to the body's.
#include <Eigen/Geometry>

#include "estimation/ekf_state.hpp"
#include "services/geometry.hpp"

namespace dronebee::estimation {

struct PoseUpdateOutcome {
  bool accepted = false;
  double mahalanobis2 = 0.0;  // r^T S^-1 r of the innovation
};

/// Residual r = [p_meas - p, Log(q_meas q^-1)] (world-frame rotation error), H selects the
/// position and attitude errors, S = H P H^T + R. Rejects when r^T S^-1 r > gate_chi2 (a gate
/// <= 0 accepts everything). Joseph-form covariance update, then the error is injected.
PoseUpdateOutcome applyPoseUpdate(FilterPoint& point, const services::PoseStamped& measurement, double gate_chi2);

/// A measured pose of a sensor frame S, T_W_S, as the pose of the body, T_W_B = T_W_S T_B_S^-1,
/// with its covariance carried through the lever arm (`body_to_sensor` is T_B_S).
services::PoseStamped bodyPoseFromSensor(const services::PoseStamped& sensor_pose,
                                         const Eigen::Isometry3d& body_to_sensor);

/// True when the covariance is finite, symmetric and positive definite.
bool isValidCovariance(const Eigen::Matrix<double, 6, 6>& covariance);

}  // namespace dronebee::estimation
