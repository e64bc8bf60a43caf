#pragma once
// Writes what the simulator produces to disk: EuRoC MAV layout (mav0/cam0, cam1, imu0,
// state_groundtruth_estimate0, each with data.csv and sensor.yaml; body.yaml), the stereo
// calibration also as an OpenCV FileStorage YAML, and an rgbd0/ folder with colour PNGs, 16-bit
// depth PNGs (millimetres, 0 = invalid, as RealSense writes them), 16-bit instance-mask PNGs and a
// labels.csv of boxes. Also the image helpers `sim render` uses.
#include <fstream>
#include <memory>
#include <string>

#include "description/sensor_params.hpp"
#include "services/camera_frames.hpp"
#include "services/geometry.hpp"
#include "services/sensor_data.hpp"
#include "sim/labelled_frame.hpp"

namespace dronebee::sim {

/// PNG writers (throw std::runtime_error naming the file if it cannot be written).
void writeGreyPng(const std::string& path, const services::Image& image);
void writeColorPng(const std::string& path, const services::Image& image);
/// Depth as a false-colour picture for people (near = red, far = blue, invalid = black).
void writeDepthPreviewPng(const std::string& path, const services::DepthImage& depth, double max_depth);
/// Colour image with the ground-truth boxes drawn on it.
void writeLabelPreviewPng(const std::string& path, const LabelledRgbdFrame& frame);
/// Stereo calibration in OpenCV FileStorage YAML (K1, D1, K2, D2, R, T, image size).
void writeOpenCvStereoCalibration(const std::string& path, const description::StereoParams& stereo);

class EurocWriter {
 public:
  /// Creates `root`/mav0/... and writes the calibration files.
  EurocWriter(const std::string& root, const description::SensorParams& sensors);
  ~EurocWriter();
  void addStereo(const services::StereoFrame& frame);
  void addImu(const services::ImuSample& sample);
  void addGroundTruth(const services::VehicleState& state, const Eigen::Vector3d& gyro_bias,
                      const Eigen::Vector3d& accel_bias);
  void addRgbd(const LabelledRgbdFrame& frame);
  int stereoCount() const { return stereo_count_; }
  int rgbdCount() const { return rgbd_count_; }

 private:
  std::string mav0_;
  std::ofstream cam0_csv_, cam1_csv_, imu_csv_, gt_csv_, rgbd_csv_, labels_csv_;
  int stereo_count_ = 0, rgbd_count_ = 0;
};

}  // namespace dronebee::sim
