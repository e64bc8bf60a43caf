#include "estimation/ekf_config.hpp"

#include <vector>

#include "config/yaml_reader.hpp"
#include "services/so3.hpp"

namespace dronebee::estimation {

EkfConfig loadEkfConfig(const std::string& path) {
  const config::YamlReader yaml(path);
  EkfConfig c;
  // The noise model and the initial uncertainty are given, not left to built-in defaults.
  for (const char* part : {"imu", "initial"}) yaml.require(part);
  yaml.readInRange("imu.accel_noise_density", c.accel_noise_density, 0.0, 10.0);
  yaml.readInRange("imu.gyro_noise_density", c.gyro_noise_density, 0.0, 10.0);
  yaml.readInRange("imu.accel_random_walk", c.accel_random_walk, 0.0, 10.0);
  yaml.readInRange("imu.gyro_random_walk", c.gyro_random_walk, 0.0, 10.0);
  double g = -c.gravity.z();
  yaml.readInRange("gravity", g, 9.0, 10.5);
  c.gravity = Eigen::Vector3d(0.0, 0.0, -g);
  if (const YAML::Node rpy = yaml.find("imu.imu_to_body_rpy_deg"); rpy.IsDefined()) {
    std::vector<double> v;
    yaml.read("imu.imu_to_body_rpy_deg", v);
    if (v.size() != 3) yaml.fail("imu.imu_to_body_rpy_deg", rpy, "expected [roll, pitch, yaw]");
    c.imu_to_body = Eigen::AngleAxisd(services::degToRad(v[2]), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(services::degToRad(v[1]), Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(services::degToRad(v[0]), Eigen::Vector3d::UnitX());
  }
  yaml.readInRange("initial.position_sigma", c.init_position_sigma, 1e-6, 100.0);
  yaml.readInRange("initial.velocity_sigma", c.init_velocity_sigma, 1e-6, 100.0);
  yaml.readInRange("initial.attitude_sigma", c.init_attitude_sigma, 1e-6, 3.2);
  yaml.readInRange("initial.accel_bias_sigma", c.init_accel_bias_sigma, 1e-9, 10.0);
  yaml.readInRange("initial.gyro_bias_sigma", c.init_gyro_bias_sigma, 1e-9, 10.0);
  yaml.readInRange("history", c.history, 0.0, 10.0);
  yaml.readInRange("gate_chi2", c.gate_chi2, -1.0, 1e6);
  double rejections = c.divergence_rejections;
  yaml.readInRange("divergence_rejections", rejections, config::Bound::wholeIn(1.0, 1e6));
  c.divergence_rejections = static_cast<int>(rejections);
  yaml.readInRange("max_position_sigma", c.max_position_sigma, 1e-3, 1e3);
  yaml.readInRange("stale_pose", c.stale_pose, 1e-3, 100.0);
  yaml.readInRange("max_imu_gap", c.max_imu_gap, 1e-4, 10.0);
  yaml.read("reinitialize_when_diverged", c.reinitialize_when_diverged);
  yaml.finish();
  return c;
}

}  // namespace dronebee::estimation
