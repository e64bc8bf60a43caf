// The EKF on real data: EuRoC V1_01_easy's whole-flight IMU (ADIS16448, 200 Hz) plus its
// vicon2gt ground-truth poses (20 Hz, the IMU/body frame in the Vicon world, z up) with noise
// added, delivered 50 ms late. Reports the position and velocity error of the live estimate (what
// a controller would read) and the drift over 1 s pose outages. Skips when the data is absent.
// Ground truth: groundtruth/V1_01_easy_vicon2gt_imu_20hz_tum.txt (see the folder's PROVENANCE.md;
// the two EuRoC ground truths disagree by 3.6 cm RMSE, below which nothing here means much).
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "estimation/error_state_ekf.hpp"
#include "services/so3.hpp"

namespace dronebee::estimation {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(DRONEBEE_SHARED_DATA_DIR) / "euroc_v101_micro";

struct GroundTruth {
  bt::Nanoseconds stamp;
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // central difference
};

std::vector<services::ImuSample> loadImu(const fs::path& csv) {
  std::vector<services::ImuSample> out;
  std::ifstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    long long ns = 0;
    double w[3], a[3];
    if (std::sscanf(line.c_str(), "%lld,%lf,%lf,%lf,%lf,%lf,%lf", &ns, &w[0], &w[1], &w[2], &a[0], &a[1], &a[2]) != 7) {
      continue;
    }
    services::ImuSample s;
    s.stamp = ns;
    s.gyro = Eigen::Vector3d(w[0], w[1], w[2]);
    s.accel = Eigen::Vector3d(a[0], a[1], a[2]);
    out.push_back(s);
  }
  return out;
}

/// TUM seconds with up to 9 decimals, read exactly (a double loses microseconds at 1.4e9 s).
bt::Nanoseconds parseSeconds(const std::string& text) {
  const auto dot = text.find('.');
  bt::Nanoseconds ns = std::stoll(text.substr(0, dot)) * bt::kNanosPerSecond;
  if (dot != std::string::npos) {
    std::string frac = text.substr(dot + 1);
    frac.resize(9, '0');
    ns += std::stoll(frac);
  }
  return ns;
}

std::vector<GroundTruth> loadTum(const fs::path& file) {
  std::vector<GroundTruth> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string t;
    double x, y, z, qx, qy, qz, qw;
    if (!(ss >> t >> x >> y >> z >> qx >> qy >> qz >> qw)) continue;
    out.push_back({parseSeconds(t), {x, y, z}, Eigen::Quaterniond(qw, qx, qy, qz).normalized()});
  }
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    out[i].velocity = (out[i + 1].position - out[i - 1].position) / bt::toSeconds(out[i + 1].stamp - out[i - 1].stamp);
  }
  return out;
}

/// `key: value` from the Kalibr-style sensor.yaml ("%YAML:1.0" files, which yaml-cpp refuses).
double yamlNumber(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1));
  }
  ADD_FAILURE() << key << " not in " << file;
  return 0.0;
}

/// T_BS rotation (sensor -> body) from the `data: [...]` list of a sensor.yaml.
Eigen::Matrix4d sensorToBody(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  const auto begin = text.find('[', text.find("T_BS"));
  const auto end = text.find(']', begin);
  std::string list = text.substr(begin + 1, end - begin - 1);
  for (char& c : list) {
    if (c == ',') c = ' ';
  }
  std::istringstream ss(list);
  Eigen::Matrix4d t;
  for (int i = 0; i < 16; ++i) ss >> t(i / 4, i % 4);
  return t;
}

TEST(EkfEuroc, V101ImuPlusNoisyDecimatedGroundTruthPoses) {
  const fs::path imu_csv = kData / "mav0/imu0/data.csv";
  const fs::path gt_file = kData / "groundtruth/V1_01_easy_vicon2gt_imu_20hz_tum.txt";
  if (!fs::exists(imu_csv) || !fs::exists(gt_file)) {
    GTEST_SKIP() << "EuRoC V1_01 data not found under " << kData
                 << " (needs mav0/imu0/data.csv and groundtruth/V1_01_easy_vicon2gt_imu_20hz_tum.txt)";
  }
  const std::vector<services::ImuSample> imu = loadImu(imu_csv);
  const std::vector<GroundTruth> gt = loadTum(gt_file);
  ASSERT_GT(imu.size(), 29000u);
  ASSERT_GT(gt.size(), 2800u);

  // The IMU is the body frame in EuRoC (imu0 T_BS = I; body.yaml defines nothing else), and the
  // ground truth is T_W_B of that frame. Use T_BS anyway, so a different rig would be handled.
  const fs::path imu_yaml = kData / "mav0/imu0/sensor.yaml";
  const Eigen::Matrix4d t_bs = sensorToBody(imu_yaml);
  ASSERT_NEAR(
      (t_bs.topLeftCorner<3, 3>().transpose() * t_bs.topLeftCorner<3, 3>() - Eigen::Matrix3d::Identity()).norm(), 0.0,
      1e-6);
  EXPECT_NEAR((t_bs.topRightCorner<3, 1>().norm()), 0.0, 1e-9) << "lever arm is not modelled";

  EkfConfig config;
  // Datasheet densities from sensor.yaml, inflated 5x (a common choice for EuRoC: the airframe
  // vibrates far more than the static Allan analysis saw).
  const double inflate = 5.0;
  config.gyro_noise_density = inflate * yamlNumber(imu_yaml, "gyroscope_noise_density");
  config.gyro_random_walk = inflate * yamlNumber(imu_yaml, "gyroscope_random_walk");
  config.accel_noise_density = inflate * yamlNumber(imu_yaml, "accelerometer_noise_density");
  config.accel_random_walk = inflate * yamlNumber(imu_yaml, "accelerometer_random_walk");
  config.imu_to_body = Eigen::Quaterniond(Eigen::Matrix3d(t_bs.topLeftCorner<3, 3>()));
  config.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  config.init_gyro_bias_sigma = 0.1;  // V1_01 starts with 0.078 rad/s on z
  ErrorStateEkf ekf(config);

  const double sigma_p = 0.01, sigma_r = 0.0087;  // like the simulator's pose sensor
  const bt::Nanoseconds latency = bt::fromMillis(50);
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto noise3 = [&](double s) -> Eigen::Vector3d { return Eigen::Vector3d(n01(rng), n01(rng), n01(rng)) * s; };

  // 1 s outages every 10 s once flying (the MAV takes off about 5.5 s after the start).
  const bt::Nanoseconds t0 = gt.front().stamp;
  const auto inOutage = [&](bt::Nanoseconds t) {
    const double s = bt::toSeconds(t - t0);
    return s >= 20.0 && std::fmod(s - 20.0, 10.0) < 1.0;
  };

  std::deque<services::PoseStamped> in_flight;
  std::size_t next_gt = 0;
  double sum_p = 0, sum_v = 0;
  int n = 0;
  std::vector<double> drifts;
  bool was_out = false;
  double worst_p = 0;
  int diverged = 0, stale_in_outage = 0;
  for (const services::ImuSample& sample : imu) {
    ekf.addImu(sample);
    // Poses whose stamp has passed: measure (noisy) now, deliver after the latency.
    while (next_gt < gt.size() && gt[next_gt].stamp <= sample.stamp) {
      const GroundTruth& g = gt[next_gt];
      // Evaluate the live estimate at this ground-truth instant (IMU and GT share stamps to us).
      if (ekf.initialized() && next_gt > 0 && next_gt + 1 < gt.size() &&
          std::llabs(sample.stamp - g.stamp) < bt::fromMillis(1)) {
        const services::VehicleState s = ekf.state();
        const double ep = (s.pose.position - g.position).norm();
        const bool out = inOutage(g.stamp);
        const EkfHealth health = ekf.health(g.stamp);
        if (health == EkfHealth::kDiverged) ++diverged;
        if (out && health == EkfHealth::kStalePose) ++stale_in_outage;
        if (!out) {
          sum_p += ep * ep;
          sum_v += (s.velocity - g.velocity).squaredNorm();
          worst_p = std::max(worst_p, ep);
          ++n;
        }
        if (was_out && !out) drifts.push_back(ep);  // first instant after the outage
        was_out = out;
      }
      if (!inOutage(g.stamp)) {
        services::PoseStamped p;
        p.stamp = g.stamp;
        p.pose.position = g.position + noise3(sigma_p);
        p.pose.orientation = services::expMap(noise3(sigma_r)) * g.orientation;
        p.covariance.setZero();
        p.covariance.diagonal() << Eigen::Vector3d::Constant(sigma_p * sigma_p),
            Eigen::Vector3d::Constant(sigma_r * sigma_r);
        in_flight.push_back(p);
      }
      ++next_gt;
    }
    while (!in_flight.empty() && in_flight.front().stamp + latency <= sample.stamp) {
      ekf.addPose(in_flight.front());
      in_flight.pop_front();
    }
  }
  ASSERT_GT(n, 2000);
  ASSERT_GE(drifts.size(), 10u);
  const double rmse_p = std::sqrt(sum_p / n), rmse_v = std::sqrt(sum_v / n);
  double drift_mean = 0, drift_max = 0;
  for (double d : drifts) {
    drift_mean += d / drifts.size();
    drift_max = std::max(drift_max, d);
  }
  std::printf(
      "[euroc] V1_01 live estimate, poses 20 Hz sigma %.0f mm / %.1f deg, 50 ms late:\n"
      "[euroc]   position RMSE %.4f m (max %.4f), velocity RMSE %.4f m/s over %d instants\n"
      "[euroc]   drift after 1 s without poses: mean %.4f m, max %.4f m (%zu outages)\n"
      "[euroc]   gyro bias (%.4f %.4f %.4f) rad/s, accel bias (%.3f %.3f %.3f) m/s^2\n"
      "[euroc]   poses accepted %llu rejected %llu late %llu\n",
      sigma_p * 1e3, services::radToDeg(sigma_r), rmse_p, worst_p, rmse_v, n, drift_mean, drift_max, drifts.size(),
      ekf.nominal().gyro_bias.x(), ekf.nominal().gyro_bias.y(), ekf.nominal().gyro_bias.z(),
      ekf.nominal().accel_bias.x(), ekf.nominal().accel_bias.y(), ekf.nominal().accel_bias.z(),
      static_cast<unsigned long long>(ekf.stats().poses_accepted),
      static_cast<unsigned long long>(ekf.stats().poses_rejected),
      static_cast<unsigned long long>(ekf.stats().poses_late));
  RecordProperty("position_rmse_m", std::to_string(rmse_p));
  RecordProperty("velocity_rmse_mps", std::to_string(rmse_v));
  RecordProperty("drift_1s_max_m", std::to_string(drift_max));
  EXPECT_LT(rmse_p, 0.03);
  EXPECT_LT(rmse_v, 0.10);
  EXPECT_LT(drift_max, 0.30);
  EXPECT_EQ(diverged, 0);
  EXPECT_GT(stale_in_outage, 0);  // 1 s outages outlast stale_pose (0.5 s): reported
  // The IMU runs 0.9 s past the last ground-truth pose: the filter must say so.
  EXPECT_EQ(ekf.health(), EkfHealth::kStalePose);
}

}  // namespace
}  // namespace dronebee::estimation
