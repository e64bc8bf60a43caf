// The whole SLAM on frames: a short simulated approach flight (the simulator driven as
// `dronebee sim record` drives it) stays tracked with a small ATE against the simulator's
// truth and gives the same poses bit for bit when run again; the real KITTI and EuRoC clips in
// ../shared/data (skipped when absent) hold their targets; bad input is refused clearly.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "estimation/slam/slam_system.hpp"
#include "estimation/slam/stereo_dataset.hpp"
#include "estimation/slam/trajectory_eval.hpp"
#include "rendered_pair.hpp"
#include "sim/dataset_writer.hpp"
#include "sim/simulator.hpp"
#include "sim/waypoint_pilot.hpp"

namespace dronebee::estimation::slam {
namespace {

namespace fs = std::filesystem;

struct Flight {
  std::vector<services::StereoFrame> frames;
  std::vector<services::ImuSample> imu;
  Trajectory truth;  // body, world ENU, every ms
  StereoCalibration calibration;
  Eigen::Isometry3d T_body_cam0 = Eigen::Isometry3d::Identity();
};

/// `seconds` of the built-in approach trajectory in the nominal world (no turbulence), seed 1.
Flight fly(double seconds) {
  Flight f;
  const sim::SimulatorConfig config = testing::defaultSimConfig();
  sim::Simulator sim(config, 1);
  const sim::WaypointPilot pilot(sim::Trajectory::load("approach", config.world));
  sim.setArmed(true);
  for (int i = 0; i < static_cast<int>(seconds * 1000); ++i) {
    if (i % 10 == 0) sim.setCommand(pilot.command(i * 1e-3, sim.groundTruth(), sim.hoverThrustPercent()));
    sim.step(sim::kPhysicsStep);
    for (const auto& s : sim.takeImu()) f.imu.push_back(s);
    for (auto& s : sim.takeStereo()) f.frames.push_back(std::move(s));
    sim.takeRgbd();
    sim.takePoses();
    sim.takeGripperFeedback();
    const services::VehicleState gt = sim.groundTruth();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = gt.pose.orientation.toRotationMatrix();
    pose.translation() = gt.pose.position;
    f.truth.poses.push_back({1e-9 * static_cast<double>(gt.stamp), pose});
  }
  const fs::path calib = fs::temp_directory_path() / "dronebee_slam_system_calib.yaml";
  sim::writeOpenCvStereoCalibration(calib.string(), config.sensors.stereo);
  f.calibration = loadOpenCvStereoCalibration(calib.string());
  const description::CameraParams& cam0 = config.sensors.stereo.cam0;
  f.T_body_cam0.linear() = cam0.body_to_camera.conjugate().toRotationMatrix();
  f.T_body_cam0.translation() = cam0.position;
  return f;
}

const Flight& approach() {
  static const Flight flight = fly(4.0);
  return flight;
}

struct SlamRun {
  std::vector<SlamOutput> outputs;
  Trajectory estimate;
};

SlamRun runOn(const Flight& f, std::size_t frames, bool imu) {
  SlamSystem slam(SlamParams{}, f.calibration, f.T_body_cam0);
  SlamRun run;
  std::size_t next_imu = 0;
  for (std::size_t k = 0; k < std::min(frames, f.frames.size()); ++k) {
    const services::StereoFrame& fr = f.frames[k];
    if (imu)
      for (; next_imu < f.imu.size() && f.imu[next_imu].stamp <= fr.left.stamp; ++next_imu)
        slam.addImu(f.imu[next_imu]);
    run.outputs.push_back(slam.processFrame(fr.left.stamp, viewOf(fr.left), viewOf(fr.right)));
  }
  for (const TrajectoryEntry& e : slam.trajectory())
    if (e.state == TrackingState::kOk)
      run.estimate.poses.push_back({1e-9 * static_cast<double>(e.stamp), e.T_world_output});
  return run;
}

TEST(SlamSystem, ASimulatedApproachStaysTrackedWithACentimetreAte) {
  const Flight& f = approach();
  ASSERT_GE(f.frames.size(), 100u);
  const SlamRun run = runOn(f, f.frames.size(), false);
  int tracked = 0, keyframes = 0;
  for (const SlamOutput& o : run.outputs) {
    tracked += o.state == TrackingState::kOk ? 1 : 0;
    keyframes += o.keyframe ? 1 : 0;
    if (o.state == TrackingState::kOk && &o != &run.outputs.front()) {
      EXPECT_TRUE(o.covariance_ok);
      EXPECT_GT(o.covariance.ldlt().vectorD().minCoeff(), 0.0);
    }
  }
  EXPECT_EQ(tracked, static_cast<int>(f.frames.size()));
  EXPECT_GT(keyframes, 1);
  const TrajectoryScore s = scoreTrajectory(run.estimate, f.truth, 0.0006);
  EXPECT_EQ(s.matched, static_cast<int>(f.frames.size()));
  EXPECT_LT(s.ate_rmse, 0.02) << "path " << s.path_length << " m";
  EXPECT_GT(s.path_length, 0.3);
}

TEST(SlamSystem, TheImuRotationPredictionKeepsItTracked) {
  const Flight& f = approach();
  const SlamRun run = runOn(f, f.frames.size(), true);
  const TrajectoryScore s = scoreTrajectory(run.estimate, f.truth, 0.0006);
  EXPECT_EQ(s.matched, static_cast<int>(f.frames.size()));
  EXPECT_LT(s.ate_rmse, 0.02);
}

TEST(SlamSystem, TheSameFramesGiveTheSamePosesBitForBit) {
  const Flight& f = approach();
  const SlamRun a = runOn(f, 40, false), b = runOn(f, 40, false);
  ASSERT_EQ(a.estimate.poses.size(), b.estimate.poses.size());
  for (std::size_t k = 0; k < a.estimate.poses.size(); ++k)
    EXPECT_TRUE(a.estimate.poses[k].pose.isApprox(b.estimate.poses[k].pose, 0.0)) << k;
}

TEST(SlamSystem, BlankFramesAreRecentlyLostThenLostAndANewMapTracksAgain) {
  const Flight& f = approach();
  ASSERT_GE(f.frames.size(), 120u);
  SlamSystem slam(SlamParams{}, f.calibration, f.T_body_cam0);
  const testing::GreyImage blank(f.frames[0].left.width, f.frames[0].left.height, 128);
  std::vector<SlamOutput> out;
  for (std::size_t k = 0; k < 120; ++k) {
    const services::StereoFrame& fr = f.frames[k];
    const bool covered = k >= 30 && k < 70;  // 1.33 s of a covered lens
    out.push_back(covered ? slam.processFrame(fr.left.stamp, blank.view(), blank.view())
                          : slam.processFrame(fr.left.stamp, viewOf(fr.left), viewOf(fr.right)));
  }
  for (std::size_t k = 1; k < 30; ++k) EXPECT_EQ(out[k].state, TrackingState::kOk) << k;
  EXPECT_EQ(out[30].state, TrackingState::kRecentlyLost);
  // Lost once recently_lost_s (1 s) has passed without a tracked frame: a new map starts there.
  std::size_t first_lost = 0;
  for (std::size_t k = 30; k < 70 && first_lost == 0; ++k)
    if (out[k].state == TrackingState::kLost) first_lost = k;
  ASSERT_GT(first_lost, 0u);
  EXPECT_TRUE(out[first_lost].new_map);
  EXPECT_NEAR(1e-9 * static_cast<double>(out[first_lost].stamp - out[29].stamp), 1.0, 0.05);
  // The lens uncovered, tracking comes back (on a map started again among the real frames).
  for (std::size_t k = 110; k < 120; ++k) EXPECT_EQ(out[k].state, TrackingState::kOk) << k;
  EXPECT_EQ(slam.trajectory().size(), 120u);
}

TEST(SlamSystem, BadInputIsRefusedClearly) {
  const Flight& f = approach();
  SlamSystem slam(SlamParams{}, f.calibration, f.T_body_cam0);
  const services::StereoFrame& fr = f.frames.front();
  slam.processFrame(fr.left.stamp, viewOf(fr.left), viewOf(fr.right));
  EXPECT_THROW(slam.processFrame(fr.left.stamp, viewOf(fr.left), viewOf(fr.right)), std::invalid_argument);
  testing::GreyImage small(100, 50);
  try {
    slam.processFrame(fr.left.stamp + 1, small.view(), small.view());
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("100x50"), std::string::npos) << e.what();
  }
  try {
    openEurocDataset("/no/such/dataset");
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/dataset"), std::string::npos) << e.what();
  }
  const fs::path empty = fs::temp_directory_path() / "dronebee_slam_empty_kitti";
  fs::create_directories(empty);
  try {
    openKittiDataset(empty.string());
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("calib.txt"), std::string::npos) << e.what();
  }
}

std::string sharedData(const std::string& name) {
  return std::string(DRONEBEE_SHARED_DATA_DIR) + "/" + name;
}

SlamRun runDataset(const StereoDataset& d, const SlamParams& params) {
  std::unique_ptr<SlamSystem> slam = d.raw ? std::make_unique<SlamSystem>(params, *d.raw, d.T_body_cam0)
                                           : std::make_unique<SlamSystem>(params, *d.rectified);
  SlamRun run;
  for (std::size_t k = 0; k < d.stamps.size(); ++k) {
    const services::Image l = readGreyImage(d.left[k]), r = readGreyImage(d.right[k]);
    run.outputs.push_back(slam->processFrame(d.stamps[k], viewOf(l), viewOf(r)));
  }
  for (const TrajectoryEntry& e : slam->trajectory())
    if (e.state == TrackingState::kOk)
      run.estimate.poses.push_back({1e-9 * static_cast<double>(e.stamp), e.T_world_output});
  return run;
}

TEST(SlamSystem, KittiClipAteIsUnderOnePercentOfThePath) {
  const std::string dir = sharedData("kitti_stereo_clip");
  if (!fs::is_directory(dir)) GTEST_SKIP() << dir << " is absent (real KITTI clip, not part of the project)";
  const StereoDataset d = openKittiDataset(dir);
  const SlamRun run = runDataset(d, loadSlamParams(testing::repoPath("configs/estimation/slam_kitti.yaml")));
  const TrajectoryScore s = scoreTrajectory(run.estimate, readKittiPoses(d.groundtruth), 0.02);
  EXPECT_EQ(s.matched, static_cast<int>(d.stamps.size()));
  EXPECT_LT(s.ate_rmse, 0.01 * s.path_length) << s.ate_rmse << " m over " << s.path_length << " m";
}

TEST(SlamSystem, EurocMicroClipIsStaticAndTracked) {
  const std::string dir = sharedData("euroc_v101_micro");
  if (!fs::is_directory(dir)) GTEST_SKIP() << dir << " is absent (real EuRoC clip, not part of the project)";
  const StereoDataset d = openEurocDataset(dir);
  const SlamRun run = runDataset(d, SlamParams{});
  ASSERT_EQ(run.estimate.poses.size(), d.stamps.size());
  // Before take-off the body moves under 2.5 mm: the estimate must stay within a centimetre.
  const Eigen::Vector3d first = run.estimate.poses.front().pose.translation();
  double worst = 0;
  for (const StampedPose& p : run.estimate.poses) worst = std::max(worst, (p.pose.translation() - first).norm());
  EXPECT_LT(worst, 0.01);
}

}  // namespace
}  // namespace dronebee::estimation::slam
