#pragma once
// A stereo pair rendered by the simulator's renderer through undistorted pinhole cameras at the
// stereo mounts of configs/sensors/default.yaml (a rectified rig: same orientation, baseline
// along x), with cam0's true optical-axis depth per pixel. Each pixel is the mean of
// `supersample` x `supersample` rendered samples: the renderer samples textures at pixel centres
// (nearest texel, no anti-aliasing), so without it a sub-pixel shift between the cameras moves
// texture edges by whole pixels only, which no sub-pixel matcher can recover; a real sensor
// pixel integrates the light over its area.
#include <algorithm>
#include <cmath>
#include <string>

#include "sim/camera_model.hpp"
#include "sim/renderer.hpp"
#include "sim/simulator.hpp"
#include "sim/world.hpp"
#include "slam_test_images.hpp"

namespace dronebee::estimation::slam::testing {

inline std::string repoPath(const std::string& relative) {
  return std::string(DRONEBEE_SOURCE_DIR) + "/" + relative;
}

inline sim::SimulatorConfig defaultSimConfig() {
  sim::SimulatorConfig c = sim::SimulatorConfig::fromFiles(repoPath("configs/vehicle/drone_bee.yaml"),
                                                           repoPath("configs/worlds/nominal.yaml"),
                                                           repoPath("configs/sensors/default.yaml"));
  c.world.turbulence.enabled = false;
  return c;
}

struct RenderedPair {
  GreyImage left, right;
  std::vector<float> depth;  // cam0, m along the optical axis (+inf: nothing)
  double fx = 0, baseline = 0;
  float depthAt(double x, double y) const {
    const int xi = static_cast<int>(std::lround(x)), yi = static_cast<int>(std::lround(y));
    return depth[static_cast<std::size_t>(yi * left.width + xi)];
  }
};

/// The rig at `body`, rendered with display gamma (as the stereo cameras do, without noise).
inline RenderedPair renderPair(const sim::World& world, const services::Pose& body,
                               const description::StereoParams& stereo, int supersample = 4) {
  const sim::Renderer renderer(world, 11);
  const services::CameraIntrinsics& k = stereo.cam0.intrinsics;
  const int n = supersample;
  // Sample (x n + i) of output pixel x sits at x + (i + 0.5) / n - 0.5.
  const double off = 0.5 * (n - 1);
  const sim::PinholeView view{k.fx * n, k.fy * n, k.cx * n + off, k.cy * n + off, k.width * n, k.height * n};
  RenderedPair pair;
  pair.fx = k.fx;
  pair.baseline = (stereo.cam0.position - stereo.cam1.position).norm();
  for (int cam = 0; cam < 2; ++cam) {
    sim::RenderBuffers b;
    renderer.render(sim::cameraPose(body, cam == 0 ? stereo.cam0 : stereo.cam1), view, b, sim::RenderMode::kColor);
    GreyImage im(k.width, k.height);
    std::vector<float> depth(im.data.size());
    for (int y = 0; y < k.height; ++y) {
      for (int x = 0; x < k.width; ++x) {
        double luma = 0, z = 0;
        for (int j = 0; j < n; ++j) {
          for (int i = 0; i < n; ++i) {
            const std::size_t s = static_cast<std::size_t>((y * n + j) * k.width * n + x * n + i);
            const Eigen::Vector3f& c = b.color[s];
            luma += std::clamp(0.299 * c.x() + 0.587 * c.y() + 0.114 * c.z(), 0.0, 1.0);
            z += b.depth[s];
          }
        }
        const std::size_t o = static_cast<std::size_t>(y * k.width + x);
        // Linear light is averaged, then the display gamma applied, as a sensor and its ISP do.
        im.data[o] = static_cast<std::uint8_t>(std::lround(255.0 * std::pow(luma / (n * n), 1.0 / 2.2)));
        depth[o] = static_cast<float>(z / (n * n));
      }
    }
    if (cam == 0) {
      pair.left = im;
      pair.depth = depth;
    } else {
      pair.right = im;
    }
  }
  return pair;
}

/// The rig `distance` m from the room's far wall (x_max), looking at it square on, away from
/// the harvesting rig, at height 2.2 m.
inline services::Pose facingWall(const sim::SimulatorConfig& cfg, double distance) {
  services::Pose body;
  const sim::CameraPose cam = sim::cameraPose(body, cfg.sensors.stereo.cam0);
  body.position = Eigen::Vector3d(cfg.world.room.x_max - distance - cam.position.x(), 0.8, 2.2);
  return body;
}

}  // namespace dronebee::estimation::slam::testing
