#pragma once
// What the onboard stack must know of its own airframe and sensors, taken from the same vehicle
// and sensor description files the simulator reads (description/): one source of truth for the
// jaw and the RGB-D camera, without the onboard binary reading them through the simulator.
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "services/sensor_data.hpp"

namespace dronebee::description {
struct VehicleParams;
struct SensorParams;
}  // namespace dronebee::description

namespace dronebee::runtime {

struct OnboardGeometry {
  services::CameraIntrinsics color_intrinsics;
  Eigen::Vector3d camera_position_body = Eigen::Vector3d::Zero();
  Eigen::Quaterniond body_to_camera = Eigen::Quaterniond::Identity();
  double depth_noise_coeff = 0.03;  // 1/m, sigma_z = coeff * z^2
  Eigen::Vector3d jaw_center_body = Eigen::Vector3d(0.84, 0, 0);
  double stroke_max = 0.10;          // m
  double jaw_open_radius = 0.09;     // m, fingertip circle at stroke 0
  double jaw_closed_radius = 0.012;  // m, at stroke_max
};

OnboardGeometry onboardGeometry(const description::VehicleParams& vehicle, const description::SensorParams& sensors);
/// Reads the vehicle and sensor YAML files of a mission configuration; throws config::ConfigError.
OnboardGeometry onboardGeometryFromFiles(const std::string& vehicle_yaml, const std::string& sensors_yaml);

}  // namespace dronebee::runtime
