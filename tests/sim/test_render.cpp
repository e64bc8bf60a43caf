// Cameras and renderer: projection of known points, stereo disparity f B / z, the depth noise
// model, labels, and byte-identical frames for the same seed.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "sim/camera_model.hpp"
#include "sim/camera_sensors.hpp"
#include "sim/depth_model.hpp"
#include "sim/renderer.hpp"
#include "sim_test_util.hpp"

namespace dronebee::sim {
namespace {

using testing::defaultConfig;

TEST(SimCamera, ProjectsKnownPointsToTheRightPixels) {
  services::CameraIntrinsics k;
  k.width = 432;
  k.height = 240;
  k.fx = 258;
  k.fy = 259;
  k.cx = 215.5;
  k.cy = 119.5;
  const Eigen::Vector2d c = projectPoint(k, Eigen::Vector3d(0, 0, 2));
  EXPECT_NEAR(c.x(), 215.5, 1e-12);
  EXPECT_NEAR(c.y(), 119.5, 1e-12);
  const Eigen::Vector2d p = projectPoint(k, Eigen::Vector3d(0.5, -0.25, 2.0));
  EXPECT_NEAR(p.x(), 215.5 + 258 * 0.25, 1e-12);
  EXPECT_NEAR(p.y(), 119.5 - 259 * 0.125, 1e-12);
  k.k1 = -0.12;
  k.k2 = 0.02;
  const Eigen::Vector2d d = projectPoint(k, Eigen::Vector3d(0.5, -0.25, 2.0));
  const double r2 = 0.25 * 0.25 + 0.125 * 0.125, s = 1 - 0.12 * r2 + 0.02 * r2 * r2;
  EXPECT_NEAR(d.x(), 215.5 + 258 * 0.25 * s, 1e-12);
  // Mount: a forward camera on a level vehicle looks along world +x, image x to the right (-y).
  const SimulatorConfig cfg = defaultConfig();
  services::Pose body;
  const CameraPose cam = cameraPose(body, cfg.sensors.stereo.cam0);
  const Eigen::Vector3d q = cam.toCamera(cam.position + Eigen::Vector3d(2.0, -0.3, 0.1));
  EXPECT_NEAR(q.z(), 2.0, 1e-12);
  EXPECT_NEAR(q.x(), 0.3, 1e-12);
  EXPECT_NEAR(q.y(), -0.1, 1e-12);
}

/// Centroid (x, y) of the pixels labelled with apple 0.
Eigen::Vector2d labelCentroid(const RenderBuffers& b) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int y = 0; y < b.height; ++y) {
    for (int x = 0; x < b.width; ++x) {
      if (b.label[static_cast<std::size_t>(y * b.width + x)] == 1) {
        sum += Eigen::Vector2d(x, y);
        ++n;
      }
    }
  }
  return n ? Eigen::Vector2d(sum / n) : Eigen::Vector2d(-1, -1);
}

TEST(SimCamera, RenderedAppleLandsOnItsProjectionAndDisparityIsFocalTimesBaselineOverDepth) {
  SimulatorConfig cfg = defaultConfig();
  World world(cfg.world, 3);
  ASSERT_FALSE(world.apples().empty());
  Renderer renderer(world, 3);
  const description::CameraParams& c0 = cfg.sensors.stereo.cam0;
  const description::CameraParams& c1 = cfg.sensors.stereo.cam1;
  const double baseline = (c0.position - c1.position).norm();
  EXPECT_NEAR(baseline, 0.10, 1e-12);
  const services::CameraIntrinsics& k = c0.intrinsics;
  const PinholeView view{k.fx, k.fy, k.cx, k.cy, k.width, k.height};
  for (double z : {0.6, 1.0, 1.5}) {
    // Vehicle in open space (facing the wall at x_max, away from the rig) with apple 0 moved
    // straight ahead of cam0 at depth z.
    services::Pose body;
    body.position = Eigen::Vector3d(2.6, 0.8, 2.2);
    const CameraPose p0 = cameraPose(body, c0), p1 = cameraPose(body, c1);
    world.apples()[0].center = p0.position + p0.rotation * Eigen::Vector3d(0.0, 0.0, z);
    RenderBuffers b0, b1;
    renderer.render(p0, view, b0);
    renderer.render(p1, view, b1);
    const Eigen::Vector2d m0 = labelCentroid(b0), m1 = labelCentroid(b1);
    const Eigen::Vector2d expect =
        projectPoint(services::CameraIntrinsics{k.width, k.height, k.fx, k.fy, k.cx, k.cy, 0, 0, 0, 0, 0},
                     p0.toCamera(world.apples()[0].center));
    EXPECT_NEAR(m0.x(), expect.x(), 0.3) << "z " << z;
    EXPECT_NEAR(m0.y(), expect.y(), 0.3) << "z " << z;
    EXPECT_NEAR(m0.x() - m1.x(), k.fx * baseline / z, 0.3) << "z " << z;
    EXPECT_NEAR(m0.y(), m1.y(), 0.3);
    // The depth buffer holds the optical-axis depth of the sphere's front surface.
    const std::size_t centre = static_cast<std::size_t>(std::lround(expect.y()) * k.width + std::lround(expect.x()));
    EXPECT_NEAR(b0.depth[centre], z - world.apples()[0].radius, 2e-3);
  }
}

TEST(SimCamera, DepthNoiseGrowsWithTheSquareOfDepthAsModelled) {
  SimulatorConfig cfg = defaultConfig();
  cfg.sensors.rgbd.depth.dropout_prob = 0.0;
  World world(cfg.world, 5);
  CameraSensors cams(cfg.sensors, world, 5);
  const double pitch_down = 5.0 * M_PI / 180;  // the RGB-D mount; pitch the body up to face the wall
  for (double z : {0.8, 1.5, 2.5}) {
    services::Pose body;
    body.orientation = Eigen::AngleAxisd(-pitch_down, Eigen::Vector3d::UnitY());
    const CameraPose cp = cameraPose(body, cfg.sensors.rgbd.color);
    body.position = Eigen::Vector3d(cfg.world.room.x_max - z - cp.position.x(), 1.0, 2.4);
    const sim::LabelledRgbdFrame f = cams.renderRgbd(body, 0, false);
    double sum = 0, sq = 0;
    int n = 0;
    for (int y = 80; y < 160; ++y) {
      for (int x = 120; x < 200; ++x) {
        const float d = f.depth.data[static_cast<std::size_t>(y * f.depth.width + x)];
        ASSERT_GT(d, 0.0f);
        sum += d;
        sq += d * d;
        ++n;
      }
    }
    const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
    EXPECT_NEAR(mean, z, 3 * depthSigma(cfg.sensors.rgbd.depth, z) / std::sqrt(n) + 1e-3);
    EXPECT_NEAR(sd, depthSigma(cfg.sensors.rgbd.depth, z), 0.10 * depthSigma(cfg.sensors.rgbd.depth, z)) << "z " << z;
  }
  EXPECT_NEAR(depthSigma(cfg.sensors.rgbd.depth, 1.0), 0.03, 1e-12);  // 3 cm at 1 m
}

TEST(SimCamera, DepthTooNearOrTooFarIsInvalid) {
  description::DepthNoiseParams p = defaultConfig().sensors.rgbd.depth;
  PixelNoise rng(1, "t");
  const std::vector<float> truth = {0.1f, 0.2f, 5.0f, 9.0f};
  for (float d : applyDepthNoise(truth, 4, 1, p, rng)) EXPECT_EQ(d, 0.0f);
}

TEST(SimCamera, RgbdFramesCarryBoxesForTheApplesInView) {
  SimulatorConfig cfg = defaultConfig();
  cfg.enable_cameras = true;
  cfg.sensors.stereo.enabled = false;
  cfg.start_height = 1.15;
  Simulator sim(cfg, 8);
  // Face the rig from 1 m away, level with the harvesting region.
  services::VehicleState s;
  s.pose.position = Eigen::Vector3d(cfg.world.rig.front_x - 1.0, 0.0, 1.15);
  sim.setVehicleState(s);
  sim.step(bt::fromMillis(40));
  const auto frames = sim.takeRgbd();
  ASSERT_EQ(frames.size(), 1u);
  const sim::LabelledRgbdFrame& f = frames[0];
  EXPECT_EQ(f.color.width, 320);
  EXPECT_EQ(f.color.height, 240);
  EXPECT_EQ(f.labels.instance_mask.size(), 320u * 240u);
  ASSERT_FALSE(f.labels.boxes.empty());
  for (const services::AppleBox& b : f.labels.boxes) {
    EXPECT_LE(b.x_min, b.x_max);
    EXPECT_GT(b.visible_fraction, 0.0);
    EXPECT_LE(b.visible_fraction, 1.0);
    EXPECT_GT(b.center_depth, 0.5);
    EXPECT_LT(b.center_depth, 1.5);
  }
}

TEST(SimCamera, RgbdCameraSeesTheOwnArmAndJawWhenEnabled) {
  SimulatorConfig cfg = defaultConfig();
  World world(cfg.world, 6);
  CameraSensors cams(cfg.sensors, world, 6);
  // Open space, facing the far wall (x_max) from 2 m: nothing of the world is nearer than ~1.8 m.
  services::Pose body;
  body.position = Eigen::Vector3d(cfg.world.room.x_max - 2.2, 0.8, 2.2);
  auto nearest = [](const std::vector<float>& d) {
    float m = std::numeric_limits<float>::infinity();
    for (float z : d) m = std::min(m, z);
    return m;
  };
  EXPECT_GT(nearest(cams.renderTrueDepth(body)), 1.5f);  // no parts set: nothing near
  const description::GripperParams& jaw = cfg.vehicle.jaw;
  cams.setVehicleParts(vehicleParts(jaw, jaw.jaw_open_radius));
  const std::vector<float> d = cams.renderTrueDepth(body);
  const int w = cfg.sensors.rgbd.color.intrinsics.width, h = cfg.sensors.rgbd.color.intrinsics.height;
  // The arm tube runs up the bottom centre of the image, close to the camera.
  EXPECT_LT(d[static_cast<std::size_t>((h - 1) * w + w / 2)], 0.35f);
  // The fingers stand where the mount says: project the top finger's middle into the image.
  const CameraPose cp = cameraPose(body, cfg.sensors.rgbd.color);
  const Eigen::Vector3d finger = jaw.jaw_center + Eigen::Vector3d(0, 0, jaw.jaw_open_radius + 0.005);
  const Eigen::Vector3d q = cp.toCamera(body.position + finger);
  const Eigen::Vector2d px = projectPoint(cfg.sensors.rgbd.color.intrinsics, q);
  ASSERT_GT(px.x(), 0);
  ASSERT_LT(px.x(), w - 1);
  ASSERT_GT(px.y(), 0);
  ASSERT_LT(px.y(), h - 1);
  const float at = d[static_cast<std::size_t>(std::lround(px.y()) * w + std::lround(px.x()))];
  // The finger there, or its spoke just in front of it (hub side).
  EXPECT_GT(at, q.z() - jaw.finger_length);
  EXPECT_LT(at, q.z() + 0.02);
  // Labels never mark the vehicle as fruit, and the colour frame still renders.
  const sim::LabelledRgbdFrame f = cams.renderRgbd(body, 0, true);
  EXPECT_TRUE(f.labels.boxes.empty());
  // Off in the config: not drawn.
  cfg.sensors.rgbd.draw_vehicle = false;
  CameraSensors off(cfg.sensors, world, 6);
  off.setVehicleParts(vehicleParts(jaw, jaw.jaw_open_radius));
  EXPECT_GT(nearest(off.renderTrueDepth(body)), 1.5f);
}

TEST(SimCamera, SameSeedGivesTheSameBytes) {
  auto frames = [](std::uint64_t seed) {
    SimulatorConfig cfg = defaultConfig();
    cfg.enable_cameras = true;
    cfg.start_height = 1.2;
    Simulator sim(cfg, seed);
    sim.step(bt::fromMillis(70));
    auto st = sim.takeStereo();
    auto rg = sim.takeRgbd();
    return std::make_pair(st, rg);
  };
  const auto a = frames(4), b = frames(4);
  ASSERT_EQ(a.first.size(), 2u);
  ASSERT_EQ(a.second.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.first[i].left.data, b.first[i].left.data);
    EXPECT_EQ(a.first[i].right.data, b.first[i].right.data);
    EXPECT_EQ(a.second[i].color.data, b.second[i].color.data);
    EXPECT_EQ(a.second[i].depth.data, b.second[i].depth.data);
  }
  EXPECT_EQ(a.first[0].left.stamp, 33'333'333);
}

}  // namespace
}  // namespace dronebee::sim
