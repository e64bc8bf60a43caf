#include "estimation/pose_update.hpp"

#include <Eigen/Cholesky>

#include "services/so3.hpp"

namespace dronebee::estimation {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

PoseUpdateOutcome applyPoseUpdate(FilterPoint& point, const services::PoseStamped& z, double gate_chi2) {
  NominalState& x = point.x;
  Covariance& p = point.P;
  Vector6 r;
  r.head<3>() = z.pose.position - x.position;
  r.tail<3>() = services::logMap(z.pose.orientation * x.orientation.conjugate());

  // H picks rows/columns kPos..kPos+2 and kAtt..kAtt+2; write P H^T and H P H^T directly.
  Eigen::Matrix<double, kErrorDim, 6> pht;
  pht.leftCols<3>() = p.middleCols<3>(kPos);
  pht.rightCols<3>() = p.middleCols<3>(kAtt);
  Matrix6 s;
  s.topRows<3>() = pht.middleRows<3>(kPos);
  s.bottomRows<3>() = pht.middleRows<3>(kAtt);
  s += z.covariance;

  const Eigen::LDLT<Matrix6> ldlt(s);
  PoseUpdateOutcome out;
  out.mahalanobis2 = r.dot(ldlt.solve(r));
  if (ldlt.info() != Eigen::Success || !std::isfinite(out.mahalanobis2) ||
      (gate_chi2 > 0.0 && out.mahalanobis2 > gate_chi2)) {
    ++point.consecutive_rejections;
    return out;
  }
  out.accepted = true;
  point.consecutive_rejections = 0;
  point.last_accepted_pose = z.stamp;

  const Eigen::Matrix<double, kErrorDim, 6> k = ldlt.solve(pht.transpose()).transpose();
  const ErrorVector dx = k * r;
  // Joseph form: stays symmetric positive semi-definite even with a gain that is not optimal
  // (a rounding-level S, or a measurement covariance that lies).
  Covariance ikh = Covariance::Identity();
  ikh.middleCols<3>(kPos) -= k.leftCols<3>();
  ikh.middleCols<3>(kAtt) -= k.rightCols<3>();
  p = ikh * p * ikh.transpose() + k * z.covariance * k.transpose();

  x.position += dx.segment<3>(kPos);
  x.velocity += dx.segment<3>(kVel);
  x.orientation = (services::expMap(dx.segment<3>(kAtt)) * x.orientation).normalized();
  x.accel_bias += dx.segment<3>(kAccBias);
  x.gyro_bias += dx.segment<3>(kGyroBias);
  // Reset Jacobian of a world-frame attitude error: G = I + [dtheta/2]x on that block.
  Covariance g = Covariance::Identity();
  g.block<3, 3>(kAtt, kAtt) += services::skew(0.5 * dx.segment<3>(kAtt));
  p = g * p * g.transpose();
  p = 0.5 * (p + p.transpose()).eval();
  return out;
}

services::PoseStamped bodyPoseFromSensor(const services::PoseStamped& sensor_pose,
                                         const Eigen::Isometry3d& body_to_sensor) {
  const Eigen::Quaterniond q_bs(body_to_sensor.rotation());
  const Eigen::Quaterniond q_wb = (sensor_pose.pose.orientation * q_bs.conjugate()).normalized();
  const Eigen::Vector3d lever = q_wb * body_to_sensor.translation();  // world frame
  services::PoseStamped out = sensor_pose;
  out.pose.orientation = q_wb;
  out.pose.position = sensor_pose.pose.position - lever;
  // p_B = p_S - Exp(dtheta) R_WB t_BS  =>  dp_B = dp_S + [R_WB t_BS]x dtheta.
  Matrix6 j = Matrix6::Identity();
  j.topRightCorner<3, 3>() = services::skew(lever);
  out.covariance = j * sensor_pose.covariance * j.transpose();
  return out;
}

bool isValidCovariance(const Matrix6& c) {
  if (!c.allFinite() || !c.isApprox(c.transpose(), 1e-9)) return false;
  const Eigen::LLT<Matrix6> llt(c);
  return llt.info() == Eigen::Success;
}

}  // namespace dronebee::estimation
