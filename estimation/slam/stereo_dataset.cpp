#include "estimation/slam/stereo_dataset.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace dronebee::estimation::slam {
namespace {

namespace fs = std::filesystem;

void requireFile(const std::string& path) {
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": no such file");
}

std::vector<std::vector<std::string>> csvRows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ','))
      cells.push_back(cell.substr(cell.find_first_not_of(' ') == std::string::npos ? 0 : cell.find_first_not_of(' ')));
    rows.push_back(cells);
  }
  return rows;
}

double toDouble(const std::string& s, const std::string& where) {
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    throw std::runtime_error(where + ": not a number: '" + s + "'");
  }
}

std::int64_t toNs(const std::string& s, const std::string& where) {
  try {
    return std::stoll(s);
  } catch (const std::exception&) {
    throw std::runtime_error(where + ": not a timestamp in ns: '" + s + "'");
  }
}

}  // namespace

StereoDataset openEurocDataset(const std::string& dir) {
  const std::string mav0 = fs::is_directory(dir + "/mav0") ? dir + "/mav0" : dir;
  if (!fs::is_directory(mav0 + "/cam0")) throw std::runtime_error(dir + ": no mav0/cam0 (not a EuRoC dataset)");
  StereoDataset d;
  d.format = "euroc";
  const std::string cam0 = mav0 + "/cam0", cam1 = mav0 + "/cam1";
  requireFile(cam0 + "/sensor.yaml");
  requireFile(cam1 + "/sensor.yaml");
  d.raw = loadEurocStereoCalibration(cam0 + "/sensor.yaml", cam1 + "/sensor.yaml");
  const std::array<double, 16> t = loadEurocCameraToBody(cam0 + "/sensor.yaml");
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.matrix() = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(t.data());
  body.linear() = Eigen::Quaterniond(body.linear()).normalized().toRotationMatrix();
  d.T_body_cam0 = body;
  const std::string csv = cam0 + "/data.csv";
  requireFile(csv);
  const auto rows = csvRows(csv);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string where = csv + ":row " + std::to_string(i + 1);
    if (rows[i].size() < 2) throw std::runtime_error(where + ": expected timestamp,filename");
    d.stamps.push_back(toNs(rows[i][0], where));
    d.left.push_back(cam0 + "/data/" + rows[i][1]);
    d.right.push_back(cam1 + "/data/" + rows[i][1]);
    requireFile(d.left.back());
    requireFile(d.right.back());
  }
  if (d.stamps.empty()) throw std::runtime_error(csv + ": no frames");
  const std::string imu = mav0 + "/imu0/data.csv";
  if (fs::is_regular_file(imu)) {
    const auto imu_rows = csvRows(imu);
    for (std::size_t i = 0; i < imu_rows.size(); ++i) {
      const std::string where = imu + ":row " + std::to_string(i + 1);
      if (imu_rows[i].size() < 7) throw std::runtime_error(where + ": expected 7 columns");
      services::ImuSample s;
      s.stamp = toNs(imu_rows[i][0], where);
      for (int k = 0; k < 3; ++k) {
        s.gyro[k] = toDouble(imu_rows[i][static_cast<std::size_t>(1 + k)], where);
        s.accel[k] = toDouble(imu_rows[i][static_cast<std::size_t>(4 + k)], where);
      }
      d.imu.push_back(s);
    }
  }
  const std::string gt = mav0 + "/state_groundtruth_estimate0/data.csv";
  if (fs::is_regular_file(gt) && !csvRows(gt).empty()) {
    d.groundtruth = gt;
    d.groundtruth_format = "euroc";
  }
  return d;
}

StereoDataset openKittiDataset(const std::string& dir) {
  StereoDataset d;
  d.format = "kitti";
  const std::string calib = dir + "/calib.txt";
  requireFile(calib);
  std::ifstream in(calib);
  std::vector<std::vector<double>> p;
  std::string line;
  while (std::getline(in, line) && p.size() < 2) {
    if (const auto colon = line.find(':'); colon != std::string::npos) line = line.substr(colon + 1);
    std::istringstream s(line);
    std::vector<double> v;
    double x;
    while (s >> x) v.push_back(x);
    if (v.size() == 12) p.push_back(v);
  }
  if (p.size() < 2) throw std::runtime_error(calib + ": expected two 3x4 projection matrices (P0, P1)");
  RectifiedGeometry g;
  g.fx = p[0][0];
  g.fy = p[0][5];
  g.cx = p[0][2];
  g.cy = p[0][6];
  g.baseline = -p[1][3] / p[1][0];
  if (!(g.fx > 0 && g.fy > 0 && g.baseline > 0))
    throw std::runtime_error(calib + ": needs fx, fy > 0 and P1[0][3] < 0 (cam1 to the right)");
  for (const char* side : {"image_l", "image_r"})
    if (!fs::is_directory(dir + "/" + side)) throw std::runtime_error(dir + ": no " + side + "/ folder");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir + "/image_l"))
    if (e.is_regular_file() && e.path().extension() == ".png") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  if (names.empty()) throw std::runtime_error(dir + "/image_l: no PNG images");
  for (const std::string& n : names) {
    d.left.push_back(dir + "/image_l/" + n);
    d.right.push_back(dir + "/image_r/" + n);
    requireFile(d.right.back());
  }
  const std::string times = dir + "/times.txt";
  if (fs::is_regular_file(times)) {
    std::ifstream t(times);
    double s;
    while (t >> s) d.stamps.push_back(static_cast<std::int64_t>(std::llround(s * 1e9)));
    if (d.stamps.size() != names.size())
      throw std::runtime_error(times + ": " + std::to_string(d.stamps.size()) + " stamps for " +
                               std::to_string(names.size()) + " frames");
  } else {
    for (std::size_t k = 0; k < names.size(); ++k) d.stamps.push_back(static_cast<std::int64_t>(k) * 100000000);
  }
  const services::Image first = readGreyImage(d.left.front());
  g.width = first.width;
  g.height = first.height;
  d.rectified = g;
  if (fs::is_regular_file(dir + "/poses.txt")) {
    d.groundtruth = dir + "/poses.txt";
    d.groundtruth_format = "kitti";
  }
  return d;
}

services::Image readGreyImage(const std::string& path) {
  const cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (m.empty()) throw std::runtime_error(path + ": cannot read the image");
  services::Image im;
  im.width = m.cols;
  im.height = m.rows;
  im.channels = 1;
  im.data.resize(static_cast<std::size_t>(m.cols) * static_cast<std::size_t>(m.rows));
  for (int y = 0; y < m.rows; ++y)
    std::copy(m.ptr<std::uint8_t>(y), m.ptr<std::uint8_t>(y) + m.cols,
              im.data.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(m.cols));
  return im;
}

}  // namespace dronebee::estimation::slam
