#pragma once
// Stereo datasets on disk, for `dronebee slam run` and the tests:
//  - EuRoC MAV layout (what `dronebee sim record` writes): mav0/cam0/data.csv drives the frames
//    (cam1's image of the same name must exist), cam0/cam1 sensor.yaml give the raw rig and
//    cam0's T_BS (camera to body), imu0/data.csv the IMU, state_groundtruth_estimate0/data.csv
//    (when it has rows) the body's ground truth;
//  - KITTI odometry: image_l/ and image_r/ (same file names, sorted), calib.txt (P0, P1 of the
//    rectified pair, with or without the `P0:` labels), times.txt (s per frame; without it
//    frame k is at k x 0.1 s), poses.txt the left camera's ground truth.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "estimation/slam/stereo_calibration.hpp"
#include "estimation/slam/stereo_rectifier.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::estimation::slam {

struct StereoDataset {
  std::string format;                          // "euroc" or "kitti"
  std::vector<std::int64_t> stamps;            // ns, per frame
  std::vector<std::string> left, right;        // image paths, per frame
  std::optional<StereoCalibration> raw;        // a raw rig (EuRoC) ...
  std::optional<RectifiedGeometry> rectified;  // ... or one that comes rectified (KITTI)
  std::optional<Eigen::Isometry3d> T_body_cam0;
  std::vector<services::ImuSample> imu;
  std::string groundtruth, groundtruth_format;  // "" when there is none
};

/// Throws std::runtime_error "PATH: what" for a missing folder or file, or a malformed one.
StereoDataset openEurocDataset(const std::string& dir);
StereoDataset openKittiDataset(const std::string& dir);

/// An 8-bit grey image read from a PNG (colour is converted); throws std::runtime_error.
services::Image readGreyImage(const std::string& path);

}  // namespace dronebee::estimation::slam
