#pragma once
// A stereo rig's calibration in OpenCV's conventions (stereoCalibrate: K, plumb-bob D =
// [k1 k2 p1 p2 k3], R and T map points from cam0 to cam1 coordinates), and its two readers: the
// OpenCV FileStorage YAML that sim::writeOpenCvStereoCalibration writes, and EuRoC's per-camera
// sensor.yaml files.
#include <array>
#include <string>

namespace dronebee::estimation::slam {

struct StereoCalibration {
  int width = 0, height = 0;
  std::array<double, 9> k1{}, k2{};  // row-major camera matrices
  std::array<double, 5> d1{}, d2{};  // k1 k2 p1 p2 k3
  std::array<double, 9> r{};         // row-major rotation cam0 -> cam1
  std::array<double, 3> t{};         // translation cam0 -> cam1, m
};

/// "" when `calibration` is usable, else "KEY: what is wrong" (the checks listed below).
std::string calibrationProblem(const StereoCalibration& calibration);

/// Reads the calibration that sim::writeOpenCvStereoCalibration writes (OpenCV FileStorage YAML:
/// image_width, image_height, K1, D1, K2, D2, R, T; D may have 4, 5 or more coefficients, only
/// the first five are used). Throws std::runtime_error "PATH: KEY: what is wrong" for a missing
/// or unreadable file, a missing key, a matrix of the wrong shape, a non-positive focal length
/// or size, an R that is not a rotation, or a zero baseline.
StereoCalibration loadOpenCvStereoCalibration(const std::string& path);

/// Reads a EuRoC rig (cam0/sensor.yaml, cam1/sensor.yaml: T_BS, resolution, pinhole intrinsics,
/// radial-tangential distortion); R, T = T_BS1^-1 T_BS0. Throws std::runtime_error as above.
StereoCalibration loadEurocStereoCalibration(const std::string& cam0_yaml, const std::string& cam1_yaml);

/// A EuRoC camera's T_BS (camera to body, row-major 4x4). Throws std::runtime_error as above.
std::array<double, 16> loadEurocCameraToBody(const std::string& cam_yaml);

}  // namespace dronebee::estimation::slam
