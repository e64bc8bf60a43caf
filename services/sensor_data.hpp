#pragma once
// Raw sensor samples as plain buffers: this header is included widely, so it must not pull in
// OpenCV. Wrap the buffers in cv::Mat (no copy) where image processing is done.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "bt_core/clock.hpp"

namespace dronebee::services {

struct ImuSample {
  bt::Nanoseconds stamp = 0;
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // specific force, m/s^2, body (FLU)
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // rad/s, body (FLU)
};

/// Pinhole intrinsics with radial-tangential (OpenCV plumb_bob) distortion.
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
};

/// Row-major image buffer. channels = 1 (grey) or 3 (RGB, in that order).
struct Image {
  bt::Nanoseconds stamp = 0;
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<std::uint8_t> data;
};

/// Depth in metres, row-major, registered to the colour image; 0 marks an invalid pixel.
struct DepthImage {
  bt::Nanoseconds stamp = 0;
  int width = 0;
  int height = 0;
  std::vector<float> data;
};

}  // namespace dronebee::services
