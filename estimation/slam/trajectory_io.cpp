#include "estimation/slam/trajectory_io.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace dronebee::estimation::slam {
namespace {

std::ifstream openOrThrow(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file");
  return in;
}

/// The numbers of a line, commas read as spaces; throws naming the line for a non-number.
std::vector<double> numbers(std::string line, const std::string& where) {
  std::replace(line.begin(), line.end(), ',', ' ');
  std::istringstream s(line);
  std::vector<double> v;
  std::string word;
  while (s >> word) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(word, &used));
      if (used != word.size()) throw std::invalid_argument(word);
    } catch (const std::exception&) {
      throw std::runtime_error(where + ": not a number: '" + word + "'");
    }
  }
  return v;
}

Eigen::Isometry3d poseOf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const std::string& where) {
  if (std::abs(q.norm() - 1.0) > 1e-3) throw std::runtime_error(where + ": the quaternion is not unit");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = p;
  return t;
}

bool blankOrComment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

/// Calls `record(numbers, "path:line")` for every line of `path` that is neither blank nor a
/// comment, so that each reader only says what its numbers mean.
template <typename Record>
void forEachRecord(const std::string& path, Record&& record) {
  std::ifstream in = openOrThrow(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (blankOrComment(line)) continue;
    const std::string where = path + ":" + std::to_string(n);
    record(numbers(line, where), where);
  }
}

}  // namespace

Trajectory readTum(const std::string& path) {
  std::ifstream in = openOrThrow(path);
  Trajectory out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = path + ":" + std::to_string(n);
    if (line.rfind("# lost ", 0) == 0) {
      const std::vector<double> v = numbers(line.substr(7), where);
      if (v.size() == 1) out.lost.push_back(v[0]);
      continue;
    }
    if (blankOrComment(line)) continue;
    const std::vector<double> v = numbers(line, where);
    if (v.size() != 8) throw std::runtime_error(where + ": expected 8 numbers (t x y z qx qy qz qw)");
    out.poses.push_back({v[0], poseOf({v[1], v[2], v[3]}, Eigen::Quaterniond(v[7], v[4], v[5], v[6]), where)});
  }
  // Stamps in ns (EuRoC, the simulator) are brought to seconds, as the reference scorer does.
  const bool ns = !out.poses.empty() && std::max_element(out.poses.begin(), out.poses.end(), [](auto& a, auto& b) {
                                          return a.t < b.t;
                                        })->t > 1e12;
  if (ns) {
    for (StampedPose& p : out.poses) p.t *= 1e-9;
    for (double& t : out.lost) t *= 1e-9;
  }
  return out;
}

Trajectory readKittiPoses(const std::string& path, double dt) {
  Trajectory out;
  forEachRecord(path, [&](const std::vector<double>& v, const std::string& where) {
    if (v.size() != 12) throw std::runtime_error(where + ": expected 12 numbers (a 3x4 [R|t], row-major)");
    Eigen::Matrix3d r;
    r << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(r).normalized().toRotationMatrix();
    t.translation() = Eigen::Vector3d(v[3], v[7], v[11]);
    out.poses.push_back({static_cast<double>(out.poses.size()) * dt, t});
  });
  return out;
}

Trajectory readEurocGroundTruth(const std::string& path) {
  Trajectory out;
  forEachRecord(path, [&](const std::vector<double>& v, const std::string& where) {
    if (v.size() < 8) throw std::runtime_error(where + ": expected at least 8 numbers (ns, p xyz, q wxyz)");
    out.poses.push_back({v[0] * 1e-9, poseOf({v[1], v[2], v[3]}, Eigen::Quaterniond(v[4], v[5], v[6], v[7]), where)});
  });
  return out;
}

Trajectory readTrajectory(const std::string& path, const std::string& format) {
  if (format == "tum") return readTum(path);
  if (format == "kitti") return readKittiPoses(path);
  if (format == "euroc") return readEurocGroundTruth(path);
  throw std::invalid_argument("trajectory format '" + format + "': expected tum, kitti or euroc");
}

void writeTumLine(std::ostream& out, double t, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d p = pose.translation();
  out << std::fixed << std::setprecision(9) << t << std::setprecision(6) << ' ' << p.x() << ' ' << p.y() << ' ' << p.z()
      << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
}

}  // namespace dronebee::estimation::slam
