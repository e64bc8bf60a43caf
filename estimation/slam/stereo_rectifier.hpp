#pragma once
// Rectification of raw (distorted, unrectified) stereo pairs, so that the matcher can search
// along rows. The rectifying rotations and projections come from cv::stereoRectify (zero
// disparity at infinity, alpha 0: only valid pixels), and the remap tables are built once, in the
// constructor; rectify() only remaps into buffers owned here.
#include <array>
#include <memory>

#include "estimation/slam/image_view.hpp"
#include "estimation/slam/stereo_calibration.hpp"

namespace dronebee::estimation::slam {

/// The rectified pinhole pair: both cameras share fx, fy, cx, cy; cam1 sits `baseline` m to
/// the right of cam0, so disparity = fx baseline / depth.
struct RectifiedGeometry {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double baseline = 0;  // m
  /// Row-major rotation from raw cam0 to rectified cam0 coordinates (cv::stereoRectify's R1;
  /// identity for a pair that came rectified), to carry a rectified pose back to the rig.
  std::array<double, 9> rectified_from_raw{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

class StereoRectifier {
 public:
  /// Throws std::invalid_argument for a calibration that fails the checks above.
  explicit StereoRectifier(const StereoCalibration& calibration);
  ~StereoRectifier();
  StereoRectifier(const StereoRectifier&) = delete;
  StereoRectifier& operator=(const StereoRectifier&) = delete;

  /// Rectifies one raw pair into buffers owned here (left() and right() until the next call).
  /// Throws std::invalid_argument for an empty image or one whose size differs from the
  /// calibration's.
  void rectify(const ImageView& left, const ImageView& right);
  ImageView left() const;
  ImageView right() const;
  const RectifiedGeometry& geometry() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dronebee::estimation::slam
