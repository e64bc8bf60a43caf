#pragma once
// Trajectories on disk: TUM (`t x y z qx qy qz qw`, seconds, Hamilton, qw last; `# lost T`
// comment lines mark frames the SLAM did not track), KITTI poses.txt (3x4 row-major per line,
// frame k at k x dt s, or at the stamps of a times file) and the EuRoC ground-truth CSV
// (ns, p, q w x y z, ...).
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace dronebee::estimation::slam {

struct StampedPose {
  double t = 0;  // s
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

struct Trajectory {
  std::vector<StampedPose> poses;  // in file order
  std::vector<double> lost;        // stamps of `# lost` lines (TUM written by `slam run`)
};

/// Throw std::runtime_error "PATH:LINE: what" for a missing file or a malformed line.
Trajectory readTum(const std::string& path);
Trajectory readKittiPoses(const std::string& path, double dt = 0.1);
Trajectory readEurocGroundTruth(const std::string& path);
/// format: "tum", "kitti" or "euroc"; throws std::invalid_argument for another.
Trajectory readTrajectory(const std::string& path, const std::string& format);

/// One TUM line (9 decimals for t, 6 for the rest).
void writeTumLine(std::ostream& out, double t, const Eigen::Isometry3d& pose);

}  // namespace dronebee::estimation::slam
