// `dronebee slam run` and `dronebee slam eval`: the stereo SLAM on a recorded dataset (EuRoC
// layout, as `dronebee sim record` writes it, or a KITTI odometry folder), and the scoring of a
// trajectory against ground truth (ATE after one SE(3) alignment, RPE).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/option_checks.hpp"
#include "estimation/slam/image_view.hpp"
#include "estimation/slam/slam_system.hpp"
#include "estimation/slam/stereo_dataset.hpp"
#include "estimation/slam/trajectory_eval.hpp"
#include "estimation/slam/trajectory_io.hpp"
#include "runtime/data_files.hpp"

namespace dronebee::apps {
namespace {

namespace slam = estimation::slam;
namespace fs = std::filesystem;

std::string scoreJson(const slam::TrajectoryScore& s) {
  std::ostringstream j;
  j << std::setprecision(6) << "\"estimates\": " << s.estimates << ", \"matched\": " << s.matched
    << ", \"lost\": " << s.lost << ", \"ate_rmse_m\": " << s.ate_rmse << ", \"ate_median_m\": " << s.ate_median
    << ", \"ate_max_m\": " << s.ate_max << ", \"path_m\": " << s.path_length << ", \"rpe_segment_m\": " << s.segment_m
    << ", \"rpe_segments\": " << s.rpe_segments << ", \"rpe_trans_percent\": " << s.rpe_trans_percent
    << ", \"rpe_rot_deg_per_m\": " << s.rpe_rot_deg_per_m;
  return j.str();
}

void printScore(const slam::TrajectoryScore& s) {
  std::cout << std::fixed << std::setprecision(4) << "ate_rmse_m=" << s.ate_rmse << " ate_median_m=" << s.ate_median
            << " ate_max_m=" << s.ate_max << " matched=" << s.matched << " of " << s.estimates << " lost=" << s.lost
            << " path_m=" << std::setprecision(2) << s.path_length
            << " ate_percent_of_path=" << (s.path_length > 0 ? 100.0 * s.ate_rmse / s.path_length : 0.0) << "\n"
            << std::setprecision(3) << "rpe_segment_m=" << s.segment_m << " segments=" << s.rpe_segments
            << " rpe_trans_percent=" << s.rpe_trans_percent << " rpe_rot_deg_per_m=" << s.rpe_rot_deg_per_m << "\n";
}

struct RunOptions {
  std::string dataset, format = "euroc", calib, params, out, json, gt, gt_format;
  int every = 1;
  bool imu = false, quiet = false;
  double max_dt = 0.02;
};

int runSlam(const RunOptions& o) {
  slam::StereoDataset d;
  try {
    d = o.format == "kitti" ? slam::openKittiDataset(o.dataset) : slam::openEurocDataset(o.dataset);
  } catch (const std::runtime_error& e) {
    throw CliError(std::string("--dataset: ") + e.what());
  }
  if (!o.calib.empty()) {
    try {
      d.raw = slam::loadOpenCvStereoCalibration(o.calib);
    } catch (const std::runtime_error& e) {
      throw CliError(std::string("--calib: ") + e.what());
    }
    d.rectified.reset();
  }
  if (!o.gt.empty()) {
    d.groundtruth = o.gt;
    d.groundtruth_format = o.gt_format.empty() ? "tum" : o.gt_format;
  }
  // The drone's rig by default; KITTI's car rig has its own values.
  const std::string params_file = !o.params.empty()
                                      ? o.params
                                      : runtime::findDataFile(o.format == "kitti" ? "configs/estimation/slam_kitti.yaml"
                                                                                  : "configs/estimation/slam.yaml");
  const slam::SlamParams params = slam::loadSlamParams(params_file);
  std::unique_ptr<slam::SlamSystem> system =
      d.raw ? std::make_unique<slam::SlamSystem>(params, *d.raw, d.T_body_cam0)
            : std::make_unique<slam::SlamSystem>(params, *d.rectified, std::nullopt);
  const bool body = d.T_body_cam0.has_value() && d.raw.has_value();
  std::cerr << "slam: " << d.stamps.size() << " frames (" << d.format << "), " << params_file << ", poses of the "
            << (body ? "body (camera-to-body from the calibration)" : "left camera") << "\n";
  std::size_t imu_next = 0;
  int tracked = 0, lost = 0, processed = 0;
  for (std::size_t k = 0; k < d.stamps.size(); k += static_cast<std::size_t>(o.every)) {
    if (o.imu)
      for (; imu_next < d.imu.size() && d.imu[imu_next].stamp <= d.stamps[k]; ++imu_next)
        system->addImu(d.imu[imu_next]);
    const services::Image left = slam::readGreyImage(d.left[k]), right = slam::readGreyImage(d.right[k]);
    const slam::SlamOutput out = system->processFrame(d.stamps[k], slam::viewOf(left), slam::viewOf(right));
    ++processed;
    (out.state == slam::TrackingState::kOk ? tracked : lost) += 1;
    if (!o.quiet && (processed % 20 == 0 || k + static_cast<std::size_t>(o.every) >= d.stamps.size()))
      std::cerr << "\rslam: frame " << processed << ", " << slam::toString(out.state) << ", " << out.inliers
                << " inliers, " << out.keyframes << " keyframes, " << out.points << " points" << std::flush;
  }
  if (!o.quiet) std::cerr << "\n";
  slam::Trajectory estimate;
  std::ostringstream tum;
  tum << "# dronebee slam run: " << (body ? "T_world_body" : "T_world_camera") << ", t x y z qx qy qz qw\n";
  for (const slam::TrajectoryEntry& e : system->trajectory()) {
    const double t = 1e-9 * static_cast<double>(e.stamp);
    if (e.state != slam::TrackingState::kOk) {
      tum << "# lost " << std::fixed << std::setprecision(9) << t << "\n";
      estimate.lost.push_back(t);
      continue;
    }
    slam::writeTumLine(tum, t, e.T_world_output);
    estimate.poses.push_back({t, e.T_world_output});
  }
  if (!o.out.empty()) openOutputFile(o.out) << tum.str();
  std::cout << "frames " << processed << ": tracked " << tracked << ", lost " << lost << "; map "
            << system->map().goodKeyFrameCount() << " keyframes, " << system->map().goodPointCount() << " points\n";
  std::string score_json;
  if (!d.groundtruth.empty()) {
    const slam::Trajectory gt = slam::readTrajectory(d.groundtruth, d.groundtruth_format);
    const slam::TrajectoryScore s = slam::scoreTrajectory(estimate, gt, o.max_dt);
    std::cout << "ground truth " << d.groundtruth << " (" << d.groundtruth_format << ")\n";
    printScore(s);
    score_json = ", " + scoreJson(s);
  }
  if (!o.json.empty())
    openOutputFile(o.json) << "{\"dataset\": \"" << o.dataset << "\", \"frames\": " << processed
                           << ", \"tracked\": " << tracked << ", \"lost_frames\": " << lost << score_json << "}\n";
  return kExitSuccess;
}

CommandRun defineRun(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.add_option("--dataset", o->dataset, "dataset folder (EuRoC: the one holding mav0/; KITTI: image_l/, calib.txt)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--format", o->format, "euroc or kitti")->check(checks::oneOf({"euroc", "kitti"}));
  app.add_option("--calib", o->calib, "stereo calibration (OpenCV YAML, raw rig) instead of the dataset's")
      ->check(CLI::ExistingFile);
  app.add_option("--params", o->params,
                 "SLAM parameters (default configs/estimation/slam.yaml, the drone's rig; slam_kitti.yaml for kitti)")
      ->check(CLI::ExistingFile);
  app.add_option("--out", o->out, "write the trajectory (TUM: t x y z qx qy qz qw)")->check(checks::outputFile());
  app.add_option("--every", o->every, "use every Nth frame")->check(checks::count());
  app.add_option("--json", o->json, "write the counts and scores as JSON (FILE)")->check(checks::outputFile());
  app.add_option("--gt", o->gt, "ground truth to score against, instead of the dataset's")->check(CLI::ExistingFile);
  app.add_option("--gt-format", o->gt_format, "tum (default for --gt), kitti or euroc")
      ->check(checks::oneOf({"tum", "kitti", "euroc"}));
  app.add_option("--max-dt", o->max_dt, "s, largest time difference of an associated pair")->check(checks::positive());
  app.add_flag("--imu", o->imu, "predict the rotation between frames with the IMU's gyro (EuRoC datasets)");
  app.add_flag("--quiet", o->quiet, "no progress line");
  return [o] { return runSlam(*o); };
}

struct EvalOptions {
  std::string est, gt, gt_format = "tum", json;
  double max_dt = 0.02, segment = 0.0;
};

int runEval(const EvalOptions& o) {
  slam::Trajectory est, gt;
  try {
    est = slam::readTum(o.est);
    gt = slam::readTrajectory(o.gt, o.gt_format);
  } catch (const std::runtime_error& e) {
    throw CliError(e.what());
  }
  slam::TrajectoryScore s;
  try {
    s = slam::scoreTrajectory(est, gt, o.max_dt, o.segment);
  } catch (const std::runtime_error& e) {
    throw CliError(e.what());
  }
  printScore(s);
  if (!o.json.empty()) openOutputFile(o.json) << "{" << scoreJson(s) << "}\n";
  return kExitSuccess;
}

CommandRun defineEval(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  app.add_option("--est", o->est, "estimated trajectory (TUM)")->required()->check(CLI::ExistingFile);
  app.add_option("--gt", o->gt, "ground truth")->required()->check(CLI::ExistingFile);
  app.add_option("--gt-format", o->gt_format, "tum, kitti (poses.txt, frame k at k x 0.1 s) or euroc (data.csv)")
      ->check(checks::oneOf({"tum", "kitti", "euroc"}));
  app.add_option("--max-dt", o->max_dt, "s, largest time difference of an associated pair")->check(checks::positive());
  app.add_option("--segment", o->segment, "m of true path per RPE segment (default: 10, or a fifth of a shorter path)")
      ->check(checks::positive());
  app.add_option("--json", o->json, "write the scores as JSON (FILE)")->check(checks::outputFile());
  return [o] { return runEval(*o); };
}

DRONEBEE_REGISTER_COMMAND(Command{{"slam", "run"},
                                  "run the stereo SLAM on a dataset (EuRoC layout or KITTI), write and score its "
                                  "trajectory",
                                  &defineRun});
DRONEBEE_REGISTER_COMMAND(Command{
    {"slam", "eval"}, "score a trajectory against ground truth (ATE after SE(3) alignment, RPE)", &defineEval});

}  // namespace
}  // namespace dronebee::apps
