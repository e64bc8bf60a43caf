#pragma once
// Pinhole camera with radial-tangential (OpenCV plumb_bob) distortion, and camera poses from the
// vehicle pose and a body-frame mount.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "description/sensor_params.hpp"
#include "services/geometry.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::sim {

/// Camera pose in the world: optical frame (x right, y down, z forward) -> world.
struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // camera -> world
  Eigen::Vector3d toCamera(const Eigen::Vector3d& world) const { return rotation.transpose() * (world - position); }
};

CameraPose cameraPose(const services::Pose& body, const description::CameraParams& mount);

/// Distorts normalised image coordinates (x/z, y/z) with k1, k2, p1, p2, k3.
Eigen::Vector2d distortNormalised(const services::CameraIntrinsics& k, const Eigen::Vector2d& xy);

/// Pixel of a point in the camera frame (z > 0), with distortion. Pixel centres are integers
/// (OpenCV convention): the centre of the top-left pixel is (0, 0).
Eigen::Vector2d projectPoint(const services::CameraIntrinsics& k, const Eigen::Vector3d& p_cam);

}  // namespace dronebee::sim
