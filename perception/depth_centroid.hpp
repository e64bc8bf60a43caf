#pragma once
// Depth to 3-D: the centre of an apple from the registered depth inside its detection, in the
// camera and the world frame, with a covariance from the depth-noise model.
//
// Only pixels that can be the apple's own skin are used: inside the inner part of its fitted disc
// (edge pixels and flying pixels live on the rim), with valid depth, and apple-coloured when the
// colour image is given (a leaf in front of the apple, or the trellis behind it, is not red).
// Depth sees the near surface of the sphere, so each pixel's depth z_i is moved back to the
// centre along the optical axis by sqrt(r^2 - s_i^2), s_i being its lateral offset from the
// centre line; r comes from the disc's radius in pixels and the depth itself. The centre depth is
// a median, then the mean of the inliers within 3 sigma_z of it (robust to holes and leakage).
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perception/apple_color.hpp"
#include "services/camera_frames.hpp"
#include "services/fruit_detector.hpp"
#include "services/fruit_map.hpp"
#include "services/geometry.hpp"

namespace dronebee::perception {

/// The RGB-D camera as mounted: intrinsics of the colour image (depth is registered to it) and the
/// body (FLU) -> optical frame (x right, y down, z forward) mount.
struct CameraMount {
  services::CameraIntrinsics intrinsics;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();                  // m, body
  Eigen::Quaterniond body_to_camera = Eigen::Quaterniond::Identity();  // rotates body vectors into camera

  /// Camera pose in the world (optical -> world) for a body pose.
  services::Pose cameraPose(const services::Pose& body) const;
};

struct DepthCentroidParams {
  double depth_noise_coeff = 0.03;          // 1/m, sigma_z = coeff * z^2 (the D435i-like model, 3 cm at 1 m)
  double min_depth = 0.2, max_depth = 4.0;  // m
  double inner_fraction = 0.75;             // use pixels within this fraction of the disc's radius
  int min_pixels = 4;
  double outlier_sigmas = 3.0;
  double center_sigma_px = 0.7;  // disc-centre uncertainty of an unoccluded apple, px
  double radius_sigma_px = 0.7;  // disc-radius uncertainty, px
  /// Apple-coloured share of the disc of a whole, unhidden apple; less widens both sigmas above.
  double complete_fill = 0.85;
  /// m, the smallest apple there is (the paper's 3-6 cm): a smaller sphere fitted to a blob is a
  /// visible piece of a larger apple, and its sigmas widen by the shortfall.
  double min_apple_radius = 0.03;
  /// m: a larger sphere is not an apple (the paper's largest is 6 cm; half as much again allows
  /// for the disc of a large apple seen partly from the side of a neighbour) and gives none.
  double max_apple_radius = 0.09;
  bool use_color = true;
  AppleColorParams color;
};

struct CentroidResult {
  Eigen::Vector3d center_camera = Eigen::Vector3d::Zero();  // m, optical frame
  Eigen::Matrix3d covariance_camera = Eigen::Matrix3d::Identity();
  services::FruitObservation observation;  // world frame
  double near_surface_depth = 0;           // m, the median of the raw depths used
};

class DepthCentroid {
 public:
  DepthCentroid(CameraMount mount, DepthCentroidParams params = {});

  /// The apple of `det` in `frame` seen from `body` (vehicle pose, body -> world). `pose_cov`
  /// (position m^2, attitude rad^2, as services::PoseStamped) adds the pose's own uncertainty.
  /// None, with the reason in `why` when given, if too few depth pixels survive.
  std::optional<CentroidResult> compute(const services::RgbdFrame& frame, const services::FruitDetection& det,
                                        const services::Pose& body,
                                        const Eigen::Matrix<double, 6, 6>* pose_cov = nullptr,
                                        std::string* why = nullptr) const;

  const CameraMount& mount() const { return mount_; }
  const DepthCentroidParams& params() const { return params_; }

 private:
  CameraMount mount_;
  DepthCentroidParams params_;
};

}  // namespace dronebee::perception
