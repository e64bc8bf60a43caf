#include "estimation/slam/stereo_calibration.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>

namespace dronebee::estimation::slam {

std::string calibrationProblem(const StereoCalibration& c) {
  if (c.width <= 0 || c.height <= 0) return "image_width, image_height: must be > 0";
  for (const auto* k : {&c.k1, &c.k2}) {
    const char* name = k == &c.k1 ? "K1" : "K2";
    const std::array<double, 9>& m = *k;
    for (double v : m)
      if (!std::isfinite(v)) return std::string(name) + ": every entry must be finite";
    if (!(m[0] > 0) || !(m[4] > 0)) return std::string(name) + ": focal lengths must be > 0";
    if (m[1] != 0 || m[3] != 0 || m[6] != 0 || m[7] != 0 || m[8] != 1)
      return std::string(name) + ": expected [fx 0 cx; 0 fy cy; 0 0 1]";
  }
  for (const auto* d : {&c.d1, &c.d2})
    for (double v : *d)
      if (!std::isfinite(v)) return std::string(d == &c.d1 ? "D1" : "D2") + ": every entry must be finite";
  const cv::Matx33d r(c.r.data());
  const cv::Matx33d e = r * r.t() - cv::Matx33d::eye();
  if (cv::norm(e, cv::NORM_INF) > 1e-6 || std::abs(cv::determinant(r) - 1.0) > 1e-6)
    return "R: not a rotation (R R^T = I and det R = 1 within 1e-6)";
  const double b = std::sqrt(c.t[0] * c.t[0] + c.t[1] * c.t[1] + c.t[2] * c.t[2]);
  if (!std::isfinite(b) || b < 1e-6) return "T: the baseline must be > 0";
  return "";
}

StereoCalibration loadOpenCvStereoCalibration(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) throw std::runtime_error(path + ": cannot open the file");
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not an OpenCV YAML/XML file (" + e.err + ")");
  }
  StereoCalibration c;
  auto fail = [&](const std::string& key, const std::string& what) -> void {
    throw std::runtime_error(path + ": " + key + ": " + what);
  };
  auto integer = [&](const char* key) {
    const cv::FileNode n = fs[key];
    if (n.empty()) fail(key, "missing");
    if (!n.isInt()) fail(key, "expected a whole number");
    return static_cast<int>(n);
  };
  auto matrix = [&](const char* key, int rows, int cols, bool any_length, double* out, std::size_t size) {
    const cv::FileNode n = fs[key];
    if (n.empty()) fail(key, "missing");
    cv::Mat m;
    try {
      n >> m;
    } catch (const cv::Exception&) {
      fail(key, "expected an opencv-matrix");
    }
    if (m.empty()) fail(key, "expected an opencv-matrix");
    m.convertTo(m, CV_64F);
    const bool shape = any_length ? (m.rows == 1 || m.cols == 1) && m.total() >= 4 : m.rows == rows && m.cols == cols;
    if (!shape)
      fail(key, "is " + std::to_string(m.rows) + "x" + std::to_string(m.cols) + ", expected " +
                    (any_length ? std::string("a row of >= 4 coefficients")
                                : std::to_string(rows) + "x" + std::to_string(cols)));
    for (std::size_t i = 0; i < size; ++i) out[i] = i < m.total() ? m.at<double>(static_cast<int>(i)) : 0.0;
  };
  c.width = integer("image_width");
  c.height = integer("image_height");
  matrix("K1", 3, 3, false, c.k1.data(), 9);
  matrix("D1", 1, 5, true, c.d1.data(), 5);
  matrix("K2", 3, 3, false, c.k2.data(), 9);
  matrix("D2", 1, 5, true, c.d2.data(), 5);
  matrix("R", 3, 3, false, c.r.data(), 9);
  matrix("T", 3, 1, false, c.t.data(), 3);
  if (const std::string why = calibrationProblem(c); !why.empty()) throw std::runtime_error(path + ": " + why);
  return c;
}

namespace {

/// One EuRoC camera: intrinsics into k, distortion into d, T_BS (sensor to body) row-major.
void readEurocCamera(const std::string& path, int& width, int& height, std::array<double, 9>& k,
                     std::array<double, 5>& d, std::array<double, 16>& t_bs) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) throw std::runtime_error(path + ": cannot open the file");
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not a EuRoC sensor.yaml (" + e.err + ")");
  }
  auto numbers = [&](const cv::FileNode& n, const std::string& key, std::size_t min_count) {
    std::vector<double> v;
    if (n.empty() || !n.isSeq()) throw std::runtime_error(path + ": " + key + ": missing or not a list");
    for (const cv::FileNode& item : n) {
      if (!item.isReal() && !item.isInt()) throw std::runtime_error(path + ": " + key + ": expected numbers");
      v.push_back(static_cast<double>(item));
    }
    if (v.size() < min_count)
      throw std::runtime_error(path + ": " + key + ": expected at least " + std::to_string(min_count) + " numbers");
    return v;
  };
  const std::vector<double> res = numbers(fs["resolution"], "resolution", 2);
  width = static_cast<int>(res[0]);
  height = static_cast<int>(res[1]);
  const std::vector<double> in = numbers(fs["intrinsics"], "intrinsics", 4);
  k = {in[0], 0, in[2], 0, in[1], in[3], 0, 0, 1};
  const std::vector<double> dist = numbers(fs["distortion_coefficients"], "distortion_coefficients", 4);
  d = {dist[0], dist[1], dist[2], dist[3], dist.size() > 4 ? dist[4] : 0.0};
  const std::vector<double> t = numbers(fs["T_BS"]["data"], "T_BS.data", 16);
  for (std::size_t i = 0; i < 16; ++i) t_bs[i] = t[i];
}

}  // namespace

StereoCalibration loadEurocStereoCalibration(const std::string& cam0_yaml, const std::string& cam1_yaml) {
  StereoCalibration c;
  std::array<double, 16> t0{}, t1{};
  int w1 = 0, h1 = 0;
  readEurocCamera(cam0_yaml, c.width, c.height, c.k1, c.d1, t0);
  readEurocCamera(cam1_yaml, w1, h1, c.k2, c.d2, t1);
  if (w1 != c.width || h1 != c.height)
    throw std::runtime_error(cam1_yaml + ": resolution: differs from " + cam0_yaml + "'s");
  // x_c1 = T_BS1^-1 T_BS0 x_c0.
  const cv::Matx44d tb0(t0.data()), tb1(t1.data());
  const cv::Matx44d t10 = tb1.inv() * tb0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) c.r[static_cast<std::size_t>(3 * i + j)] = t10(i, j);
    c.t[static_cast<std::size_t>(i)] = t10(i, 3);
  }
  // The extrinsics are printed to 12 digits: make R exactly orthonormal before it is checked.
  cv::Matx33d r(c.r.data());
  cv::Mat w, u, vt;
  cv::SVDecomp(r, w, u, vt);
  const cv::Mat ortho = u * vt;
  for (int i = 0; i < 9; ++i) c.r[static_cast<std::size_t>(i)] = ortho.at<double>(i / 3, i % 3);
  if (const std::string why = calibrationProblem(c); !why.empty())
    throw std::runtime_error(cam0_yaml + ", " + cam1_yaml + ": " + why);
  return c;
}

std::array<double, 16> loadEurocCameraToBody(const std::string& cam_yaml) {
  StereoCalibration unused;
  std::array<double, 16> t{};
  readEurocCamera(cam_yaml, unused.width, unused.height, unused.k1, unused.d1, t);
  return t;
}

}  // namespace dronebee::estimation::slam
