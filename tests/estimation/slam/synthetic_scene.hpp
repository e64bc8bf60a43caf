#pragma once
// Synthetic stereo geometry for the optimisation tests: a rectified 432x240 rig (fx 258,
// baseline 0.10 m, as configs/sensors/default.yaml), random points in front of it, and exact
// (or seeded-noisy) observations of them.
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "estimation/slam/frame.hpp"
#include "estimation/slam/stereo_rectifier.hpp"

namespace dronebee::estimation::slam::testing {

inline RectifiedGeometry syntheticCamera() {
  RectifiedGeometry g;
  g.width = 432;
  g.height = 240;
  g.fx = g.fy = 258.0;
  g.cx = 215.5;
  g.cy = 119.5;
  g.baseline = 0.10;
  return g;
}

/// T_cw of a camera at `centre` (world), turned by `yaw` about the world y axis (the camera's
/// frame is x right, y down, z forward and the world is the first camera's).
inline Eigen::Isometry3d cameraAt(const Eigen::Vector3d& centre, double yaw) {
  Eigen::Isometry3d T_wc = Eigen::Isometry3d::Identity();
  T_wc.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T_wc.translation() = centre;
  return T_wc.inverse();
}

/// `n` points 1.5 to 6 m in front of the world origin's camera, spread over its view.
inline std::vector<Eigen::Vector3d> randomPoints(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> depth(1.5, 6.0), side(-0.7, 0.7), up(-0.4, 0.4);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const double z = depth(rng);
    out.emplace_back(side(rng) * z, up(rng) * z, z);
  }
  return out;
}

/// A small rigid perturbation: rotation of `angle` rad about a fixed skew axis, `shift` m.
inline Eigen::Isometry3d perturbation(double angle, double shift) {
  Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
  d.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()).toRotationMatrix();
  d.translation() = shift * Eigen::Vector3d(0.6, 0.2, -0.77).normalized();
  return d;
}

inline double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

}  // namespace dronebee::estimation::slam::testing
