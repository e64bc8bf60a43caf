#pragma once
// Rendered test frames: the simulator's rig and camera with apples moved to known places.
#include <memory>
#include <string>

#include "perception/depth_centroid.hpp"
#include "sim/camera_model.hpp"
#include "sim/camera_sensors.hpp"
#include "sim/simulator.hpp"
#include "sim/world.hpp"

namespace dronebee::perception::testing {

inline std::string repoPath(const std::string& relative) {
  return std::string(DRONEBEE_SOURCE_DIR) + "/" + relative;
}

/// The nominal rig seen by the RGB-D camera; apples can be moved before rendering.
struct RigScene {
  explicit RigScene(std::uint64_t seed = 3, const std::string& world_name = "nominal")
      : config(sim::SimulatorConfig::fromFiles(repoPath("configs/vehicle/drone_bee.yaml"),
                                               repoPath("configs/worlds/" + world_name + ".yaml"),
                                               repoPath("configs/sensors/default.yaml"))),
        world(config.world, seed),
        cameras(std::make_unique<sim::CameraSensors>(config.sensors, world, seed)) {
    body.position = Eigen::Vector3d(config.world.rig.front_x - 1.1, 0.0, 1.15);
  }
  /// Sends every apple far behind the camera (out of view).
  void hideApples() {
    for (sim::Apple& a : world.apples()) a.center = Eigen::Vector3d(-2.5, 0.0, 1.0) + a.id * Eigen::Vector3d(0, 0.2, 0);
  }
  /// Puts apple `i` at camera-frame point `p_cam` (x right, y down, z forward).
  void placeInView(std::size_t i, const Eigen::Vector3d& p_cam) {
    const sim::CameraPose cp = sim::cameraPose(body, config.sensors.rgbd.color);
    world.apples()[i].center = cp.position + cp.rotation * p_cam;
  }
  sim::LabelledRgbdFrame render() { return cameras->renderRgbd(body, 0, true); }
  CameraMount mount() const {
    const description::CameraParams& c = config.sensors.rgbd.color;
    return {c.intrinsics, c.position, c.body_to_camera};
  }

  sim::SimulatorConfig config;
  sim::World world;
  std::unique_ptr<sim::CameraSensors> cameras;
  services::Pose body;
};

}  // namespace dronebee::perception::testing
