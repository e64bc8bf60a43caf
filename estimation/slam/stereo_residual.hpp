#pragma once
// The Ceres cost of one stereo (or left-only) observation, shared by the motion-only pose
// optimisation and the local bundle adjustment. Included by .cpp files only: it brings in Ceres.
//
// A pose is optimised as a 6-vector delta = (omega, v) on the left of a base pose held in the
// cost (T_cw = Exp(delta) T_cw_base: p_c = Rot(omega) (R0 p_w + t0) + v), so that the solver
// works on a minimal, singularity-free chart around the current estimate and the covariance
// of delta at 0 is directly that of a small left perturbation.
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>

#include "estimation/slam/stereo_rectifier.hpp"

namespace dronebee::estimation::slam {

/// What is observed: left (u, v) and right u (< 0: left only), with the pixel sigma it is
/// weighted by.
struct PixelObservation {
  double u = 0, v = 0, u_right = -1;
  double sigma = 1;
  bool stereo() const { return u_right >= 0; }
  int dims() const { return stereo() ? 3 : 2; }
};

/// Whitened residuals of `obs` for the world point `p_w` seen from Exp(delta) T_base.
template <typename T>
void stereoResiduals(const RectifiedGeometry& cam, const PixelObservation& obs, const Eigen::Matrix3d& r0,
                     const Eigen::Vector3d& t0, const T* delta, const T* p_w, T* residuals) {
  T base[3];
  for (int i = 0; i < 3; ++i) base[i] = T(r0(i, 0)) * p_w[0] + T(r0(i, 1)) * p_w[1] + T(r0(i, 2)) * p_w[2] + T(t0(i));
  T p[3];
  ceres::AngleAxisRotatePoint(delta, base, p);
  for (int i = 0; i < 3; ++i) p[i] += delta[3 + i];
  // A point behind the camera has no projection; a large, smooth residual pushes it out as an outlier.
  const T z = p[2] > T(1e-6) ? p[2] : T(1e-6);
  const T u = T(cam.fx) * p[0] / z + T(cam.cx);
  const T v = T(cam.fy) * p[1] / z + T(cam.cy);
  const T inv_sigma = T(1.0 / obs.sigma);
  residuals[0] = (u - T(obs.u)) * inv_sigma;
  residuals[1] = (v - T(obs.v)) * inv_sigma;
  if (obs.stereo()) residuals[2] = (u - T(cam.fx * cam.baseline) / z - T(obs.u_right)) * inv_sigma;
}

/// The pose delta alone (the point fixed): motion-only optimisation.
struct PoseOnlyCost {
  RectifiedGeometry cam;
  PixelObservation obs;
  Eigen::Matrix3d r0;
  Eigen::Vector3d t0;
  Eigen::Vector3d p_w;
  template <typename T>
  bool operator()(const T* delta, T* residuals) const {
    const T p[3] = {T(p_w.x()), T(p_w.y()), T(p_w.z())};
    stereoResiduals(cam, obs, r0, t0, delta, p, residuals);
    return true;
  }
  static ceres::CostFunction* create(const RectifiedGeometry& cam, const PixelObservation& obs,
                                     const Eigen::Isometry3d& base, const Eigen::Vector3d& p_w) {
    auto* f = new PoseOnlyCost{cam, obs, base.linear(), base.translation(), p_w};
    if (obs.stereo()) return new ceres::AutoDiffCostFunction<PoseOnlyCost, 3, 6>(f);
    return new ceres::AutoDiffCostFunction<PoseOnlyCost, 2, 6>(f);
  }
};

/// The pose delta and the point: bundle adjustment.
struct PosePointCost {
  RectifiedGeometry cam;
  PixelObservation obs;
  Eigen::Matrix3d r0;
  Eigen::Vector3d t0;
  template <typename T>
  bool operator()(const T* delta, const T* p_w, T* residuals) const {
    stereoResiduals(cam, obs, r0, t0, delta, p_w, residuals);
    return true;
  }
  static ceres::CostFunction* create(const RectifiedGeometry& cam, const PixelObservation& obs,
                                     const Eigen::Isometry3d& base) {
    auto* f = new PosePointCost{cam, obs, base.linear(), base.translation()};
    if (obs.stereo()) return new ceres::AutoDiffCostFunction<PosePointCost, 3, 6, 3>(f);
    return new ceres::AutoDiffCostFunction<PosePointCost, 2, 6, 3>(f);
  }
};

/// Exp(delta) T: the pose a solved delta stands for.
inline Eigen::Isometry3d applyDelta(const double* delta, const Eigen::Isometry3d& base) {
  const Eigen::Vector3d omega(delta[0], delta[1], delta[2]);
  const double angle = omega.norm();
  Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
  if (angle > 0) d.linear() = Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
  d.translation() = Eigen::Vector3d(delta[3], delta[4], delta[5]);
  Eigen::Isometry3d out = d * base;
  // Re-orthonormalise: many small products drift off SO(3).
  out.linear() = Eigen::Quaterniond(out.linear()).normalized().toRotationMatrix();
  return out;
}

/// Squared whitened error of `obs` for a camera-frame point (no robust loss), or a huge value
/// for a point not in front of the camera.
inline double chi2(const RectifiedGeometry& cam, const PixelObservation& obs, const Eigen::Vector3d& p_c) {
  if (p_c.z() <= 1e-6) return 1e12;
  const double u = cam.fx * p_c.x() / p_c.z() + cam.cx, v = cam.fy * p_c.y() / p_c.z() + cam.cy;
  double e = (u - obs.u) * (u - obs.u) + (v - obs.v) * (v - obs.v);
  if (obs.stereo()) {
    const double ur = u - cam.fx * cam.baseline / p_c.z();
    e += (ur - obs.u_right) * (ur - obs.u_right);
  }
  return e / (obs.sigma * obs.sigma);
}

/// The chi-square 95 % bounds of 2 and 3 degrees of freedom: the outlier thresholds, and the
/// Huber loss's width (its square root).
constexpr double kChi2Mono = 5.991;
constexpr double kChi2Stereo = 7.815;
inline double chi2Bound(const PixelObservation& obs) {
  return obs.stereo() ? kChi2Stereo : kChi2Mono;
}

}  // namespace dronebee::estimation::slam
