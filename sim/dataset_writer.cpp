#include "sim/dataset_writer.hpp"

#include <filesystem>
#include <iomanip>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace dronebee::sim {

namespace fs = std::filesystem;

namespace {

void writePng(const std::string& path, const cv::Mat& m) {
  if (!cv::imwrite(path, m)) throw std::runtime_error(path + ": cannot write PNG");
}

cv::Mat rgbToBgr(const services::Image& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

std::ofstream openCsv(const std::string& path, const std::string& header) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot create file");
  out << header << "\n" << std::setprecision(9);
  return out;
}

std::string matrixYaml(const Eigen::Matrix4d& t) {
  std::ostringstream s;
  s << std::setprecision(12) << "T_BS:\n  cols: 4\n  rows: 4\n  data: [";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) s << t(r, c) << (r == 3 && c == 3 ? "]\n" : ", ");
  }
  return s.str();
}

/// Camera -> body transform (EuRoC T_BS; our body frame is the IMU frame).
Eigen::Matrix4d cameraToBody(const description::CameraParams& c) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = c.body_to_camera.conjugate().toRotationMatrix();
  t.topRightCorner<3, 1>() = c.position;
  return t;
}

void writeCameraYaml(const std::string& path, const std::string& comment, const description::CameraParams& c,
                     double rate) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot create file");
  const services::CameraIntrinsics& k = c.intrinsics;
  out << std::setprecision(12) << "%YAML:1.0\nsensor_type: camera\ncomment: " << comment << "\n"
      << matrixYaml(cameraToBody(c)) << "rate_hz: " << rate << "\nresolution: [" << k.width << ", " << k.height
      << "]\ncamera_model: pinhole\nintrinsics: [" << k.fx << ", " << k.fy << ", " << k.cx << ", " << k.cy
      << "] #fu, fv, cu, cv\ndistortion_model: radial-tangential\n"
      << "distortion_coefficients: [" << k.k1 << ", " << k.k2 << ", " << k.p1 << ", " << k.p2 << "]\n";
}

std::string stampName(bt::Nanoseconds t) {
  return std::to_string(t) + ".png";
}

}  // namespace

void writeGreyPng(const std::string& path, const services::Image& image) {
  writePng(path, cv::Mat(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.data.data())));
}

void writeColorPng(const std::string& path, const services::Image& image) {
  writePng(path, rgbToBgr(image));
}

void writeDepthPreviewPng(const std::string& path, const services::DepthImage& depth, double max_depth) {
  cv::Mat d(depth.height, depth.width, CV_32FC1, const_cast<float*>(depth.data.data()));
  cv::Mat scaled;
  d.convertTo(scaled, CV_8UC1, -255.0 / max_depth, 255.0);
  cv::Mat colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar(0, 0, 0), d <= 0.0f);
  writePng(path, colour);
}

void writeLabelPreviewPng(const std::string& path, const LabelledRgbdFrame& frame) {
  cv::Mat bgr = rgbToBgr(frame.color);
  for (const services::AppleBox& b : frame.labels.boxes) {
    const cv::Scalar colour = b.visible_fraction > 0.6 ? cv::Scalar(255, 255, 0) : cv::Scalar(0, 255, 255);
    cv::rectangle(bgr, cv::Point(b.x_min, b.y_min), cv::Point(b.x_max, b.y_max), colour, 1);
    cv::putText(bgr, std::to_string(b.id), cv::Point(b.x_min, std::max(8, b.y_min - 2)), cv::FONT_HERSHEY_PLAIN, 0.7,
                colour);
  }
  writePng(path, bgr);
}

void writeOpenCvStereoCalibration(const std::string& path, const description::StereoParams& stereo) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error(path + ": cannot create file");
  // The return type is spelled out: deduced, it would be the comma initializer, which points into
  // a temporary matrix that is gone when the caller writes it (and an empty matrix is written).
  auto k = [](const services::CameraIntrinsics& i) -> cv::Mat {
    return (cv::Mat_<double>(3, 3) << i.fx, 0, i.cx, 0, i.fy, i.cy, 0, 0, 1);
  };
  auto d = [](const services::CameraIntrinsics& i) -> cv::Mat {
    return (cv::Mat_<double>(1, 5) << i.k1, i.k2, i.p1, i.p2, i.k3);
  };
  // R, T map points from cam0 to cam1 coordinates (OpenCV stereoCalibrate convention).
  const Eigen::Matrix4d t0 = cameraToBody(stereo.cam0), t1 = cameraToBody(stereo.cam1);
  const Eigen::Matrix4d t10 = t1.inverse() * t0;
  cv::Mat r(3, 3, CV_64F), tr(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.at<double>(i, j) = t10(i, j);
    tr.at<double>(i, 0) = t10(i, 3);
  }
  fs << "image_width" << stereo.cam0.intrinsics.width << "image_height" << stereo.cam0.intrinsics.height;
  fs << "K1" << k(stereo.cam0.intrinsics) << "D1" << d(stereo.cam0.intrinsics);
  fs << "K2" << k(stereo.cam1.intrinsics) << "D2" << d(stereo.cam1.intrinsics);
  fs << "R" << r << "T" << tr << "capture_skew_s" << stereo.skew;
}

EurocWriter::EurocWriter(const std::string& root, const description::SensorParams& sensors) : mav0_(root + "/mav0") {
  for (const char* sub :
       {"cam0/data", "cam1/data", "imu0", "state_groundtruth_estimate0", "rgbd0/color", "rgbd0/depth", "rgbd0/mask"}) {
    std::error_code ec;
    fs::create_directories(mav0_ + "/" + sub, ec);
    if (ec) throw std::runtime_error(mav0_ + "/" + sub + ": cannot create directory: " + ec.message());
  }
  writeCameraYaml(mav0_ + "/cam0/sensor.yaml", "Drone-Bee sim stereo left", sensors.stereo.cam0,
                  sensors.stereo.rate_hz);
  writeCameraYaml(mav0_ + "/cam1/sensor.yaml", "Drone-Bee sim stereo right", sensors.stereo.cam1,
                  sensors.stereo.rate_hz);
  writeCameraYaml(mav0_ + "/rgbd0/sensor.yaml", "Drone-Bee sim RGB-D colour (depth registered)", sensors.rgbd.color,
                  sensors.rgbd.rate_hz);
  writeOpenCvStereoCalibration(mav0_ + "/stereo_calibration_opencv.yaml", sensors.stereo);
  {
    std::ofstream imu(mav0_ + "/imu0/sensor.yaml");
    const description::ImuParams& p = sensors.imu;
    imu << std::setprecision(9) << "%YAML:1.0\nsensor_type: imu\ncomment: Drone-Bee sim IMU (MPU-class)\n"
        << matrixYaml(Eigen::Matrix4d::Identity()) << "rate_hz: " << p.rate_hz
        << "\ngyroscope_noise_density: " << p.gyro_noise_density << "\ngyroscope_random_walk: " << p.gyro_random_walk
        << "\naccelerometer_noise_density: " << p.accel_noise_density
        << "\naccelerometer_random_walk: " << p.accel_random_walk << "\n";
    std::ofstream gt(mav0_ + "/state_groundtruth_estimate0/sensor.yaml");
    gt << "%YAML:1.0\nsensor_type: visual-inertial\ncomment: Simulator ground truth of the body (IMU) frame.\n"
       << matrixYaml(Eigen::Matrix4d::Identity());
    std::ofstream body(mav0_ + "/body.yaml");
    body << "%YAML:1.0\ncomment: Drone-Bee (simulated)\n";
  }
  cam0_csv_ = openCsv(mav0_ + "/cam0/data.csv", "#timestamp [ns],filename");
  cam1_csv_ = openCsv(mav0_ + "/cam1/data.csv", "#timestamp [ns],filename");
  imu_csv_ = openCsv(mav0_ + "/imu0/data.csv",
                     "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
                     "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]");
  gt_csv_ = openCsv(mav0_ + "/state_groundtruth_estimate0/data.csv",
                    "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], "
                    "q_RS_y [], q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], "
                    "b_w_RS_S_x [rad s^-1], b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], "
                    "b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], b_a_RS_S_z [m s^-2]");
  rgbd_csv_ = openCsv(mav0_ + "/rgbd0/data.csv", "#timestamp [ns],color,depth_mm,mask");
  labels_csv_ = openCsv(mav0_ + "/rgbd0/labels.csv",
                        "#timestamp [ns],apple_id,x_min,y_min,x_max,y_max,visible_pixels,"
                        "visible_fraction,center_depth [m]");
}

EurocWriter::~EurocWriter() = default;

void EurocWriter::addStereo(const services::StereoFrame& f) {
  // EuRoC keys both cameras by one timestamp: cam0's; cam1's own capture time is its file name
  // only when the rig is skewed (then the rows differ, as on an unsynchronised rig).
  writeGreyPng(mav0_ + "/cam0/data/" + stampName(f.left.stamp), f.left);
  writeGreyPng(mav0_ + "/cam1/data/" + stampName(f.right.stamp), f.right);
  cam0_csv_ << f.left.stamp << "," << stampName(f.left.stamp) << "\n";
  cam1_csv_ << f.right.stamp << "," << stampName(f.right.stamp) << "\n";
  ++stereo_count_;
}

void EurocWriter::addImu(const services::ImuSample& s) {
  imu_csv_ << s.stamp << "," << s.gyro.x() << "," << s.gyro.y() << "," << s.gyro.z() << "," << s.accel.x() << ","
           << s.accel.y() << "," << s.accel.z() << "\n";
}

void EurocWriter::addGroundTruth(const services::VehicleState& s, const Eigen::Vector3d& bg,
                                 const Eigen::Vector3d& ba) {
  const Eigen::Quaterniond& q = s.pose.orientation;
  gt_csv_ << s.stamp << "," << s.pose.position.x() << "," << s.pose.position.y() << "," << s.pose.position.z() << ","
          << q.w() << "," << q.x() << "," << q.y() << "," << q.z() << "," << s.velocity.x() << "," << s.velocity.y()
          << "," << s.velocity.z() << "," << bg.x() << "," << bg.y() << "," << bg.z() << "," << ba.x() << "," << ba.y()
          << "," << ba.z() << "\n";
}

void EurocWriter::addRgbd(const LabelledRgbdFrame& f) {
  const std::string name = stampName(f.color.stamp);
  writeColorPng(mav0_ + "/rgbd0/color/" + name, f.color);
  cv::Mat mm(f.depth.height, f.depth.width, CV_16UC1);
  for (int i = 0; i < f.depth.width * f.depth.height; ++i) {
    mm.at<std::uint16_t>(i) = static_cast<std::uint16_t>(
        std::clamp(f.depth.data[static_cast<std::size_t>(i)] * 1000.0f + 0.5f, 0.0f, 65535.0f));
  }
  writePng(mav0_ + "/rgbd0/depth/" + name, mm);
  if (!f.labels.instance_mask.empty()) {
    writePng(mav0_ + "/rgbd0/mask/" + name, cv::Mat(f.labels.height, f.labels.width, CV_16UC1,
                                                    const_cast<std::uint16_t*>(f.labels.instance_mask.data())));
  }
  rgbd_csv_ << f.color.stamp << ",color/" << name << ",depth/" << name << ",mask/" << name << "\n";
  for (const services::AppleBox& b : f.labels.boxes) {
    labels_csv_ << f.color.stamp << "," << b.id << "," << b.x_min << "," << b.y_min << "," << b.x_max << "," << b.y_max
                << "," << b.visible_pixels << "," << b.visible_fraction << "," << b.center_depth << "\n";
  }
  ++rgbd_count_;
}

}  // namespace dronebee::sim
