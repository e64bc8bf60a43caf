#pragma once
// The closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9): the jaw's
// contact with a trellis batten (sim/gripper) and a line of sight against the own arm
// (planning/view_model) ask the same question.
#include <algorithm>
#include <utility>

#include <Eigen/Core>

namespace dronebee::services {

/// The closest points of segments p0-p1 and q0-q1: (on p0-p1, on q0-q1). Degenerate segments
/// (points) are allowed.
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> closestPointsOfSegments(const Eigen::Vector3d& p0,
                                                                           const Eigen::Vector3d& p1,
                                                                           const Eigen::Vector3d& q0,
                                                                           const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-12 && e <= 1e-12) return {p0, q0};
  if (a <= 1e-12) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-12) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-12 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {p0 + d1 * s, q0 + d2 * t};
}

}  // namespace dronebee::services
