#pragma once
// Small SO(3) helpers shared by the controller and the estimator: hat/vee, exponential and
// logarithm maps. Eigen only, inline, so any service-level code may use them.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dronebee::services {

constexpr double kPi = 3.14159265358979323846;

constexpr double degToRad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double radToDeg(double rad) {
  return rad * 180.0 / kPi;
}

/// Angle wrapped to (-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

/// [v]x: the matrix with skew(v) * w == v.cross(w).
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// Inverse of skew() for a skew-symmetric matrix (reads the lower-left entries).
inline Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return {m(2, 1), m(0, 2), m(1, 0)};
}

/// Unit quaternion of the rotation vector `phi` (axis * angle, rad).
inline Eigen::Quaterniond expMap(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  // Second-order series below 1e-8 rad: sin(x/2)/x loses nothing there, and we avoid 0/0.
  if (angle < 1e-8) {
    return Eigen::Quaterniond(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()).normalized();
  }
  const Eigen::Vector3d axis = phi / angle;
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
}

/// Rotation vector of a unit quaternion, angle in [0, pi].
inline Eigen::Vector3d logMap(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // shortest rotation: same rotation, angle <= pi
  const double sin_half = q.vec().norm();
  if (sin_half < 1e-10) return 2.0 * q.vec();
  const double angle = 2.0 * std::atan2(sin_half, q.w());
  return q.vec() * (angle / sin_half);
}

}  // namespace dronebee::services
