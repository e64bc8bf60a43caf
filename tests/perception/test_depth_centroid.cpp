// Depth to 3-D: the sphere-radius correction on an exact sphere, robustness to holes, edge and
// background pixels, a covariance that matches the error under the depth-noise model, and the
// world frame through the vehicle pose.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "perception/depth_centroid.hpp"
#include "perception_test_util.hpp"

namespace dronebee::perception {
namespace {

// A synthetic RGB-D frame of one sphere (centre c, camera frame) in front of a wall at `wall` m:
// exact ray-sphere depth, red skin, grey wall.
sim::LabelledRgbdFrame sphereFrame(const services::CameraIntrinsics& k, const Eigen::Vector3d& c, double r, double wall,
                                   double noise_coeff, std::mt19937* rng, services::FruitDetection* det) {
  sim::LabelledRgbdFrame f;
  f.color.width = f.depth.width = k.width;
  f.color.height = f.depth.height = k.height;
  f.color.channels = 3;
  f.color.data.assign(static_cast<std::size_t>(k.width * k.height * 3), 120);
  f.depth.data.assign(static_cast<std::size_t>(k.width * k.height), static_cast<float>(wall));
  std::normal_distribution<double> n(0, 1);
  int x0 = k.width, y0 = k.height, x1 = -1, y1 = -1;
  for (int y = 0; y < k.height; ++y) {
    for (int x = 0; x < k.width; ++x) {
      const Eigen::Vector3d d((x - k.cx) / k.fx, (y - k.cy) / k.fy, 1.0);
      const double qa = d.squaredNorm(), qb = d.dot(c), disc = qb * qb - qa * (c.squaredNorm() - r * r);
      const std::size_t i = static_cast<std::size_t>(y * k.width + x);
      double z = wall;
      if (disc >= 0) {
        z = (qb - std::sqrt(disc)) / qa;
        f.color.data[3 * i] = 200, f.color.data[3 * i + 1] = 40, f.color.data[3 * i + 2] = 30;
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      }
      if (rng) z += noise_coeff * z * z * n(*rng);
      f.depth.data[i] = static_cast<float>(z);
    }
  }
  det->x_min = x0, det->y_min = y0, det->x_max = x1, det->y_max = y1;
  det->confidence = 1;
  // The disc as the colour detector fits it: box centre and half the box.
  det->center_x = 0.5 * (x0 + x1), det->center_y = 0.5 * (y0 + y1);
  det->radius_px = 0.5 * std::max(x1 - x0 + 1, y1 - y0 + 1);
  return f;
}

CameraMount forwardMount() {
  CameraMount m;
  m.intrinsics = {320, 240, 307.5, 307.5, 159.5, 119.5, 0, 0, 0, 0, 0};
  // Optical z forward along body x, optical x right = body -y, optical y down = body -z.
  Eigen::Matrix3d r_cb;
  r_cb << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  m.body_to_camera = Eigen::Quaterniond(r_cb);
  m.position = Eigen::Vector3d(0.2, 0.0, -0.02);
  return m;
}

TEST(DepthCentroid, SphereRadiusCorrectionRecoversTheCentreNotTheNearSurface) {
  const CameraMount m = forwardMount();
  for (double r : {0.03, 0.06}) {
    for (double z : {0.5, 1.0, 1.5}) {
      const Eigen::Vector3d c(0.05, -0.03, z);
      services::FruitDetection det;
      const auto f = sphereFrame(m.intrinsics, c, r, z + 0.4, 0, nullptr, &det);
      const DepthCentroid dc(m);
      const auto res = dc.compute(f, det, services::Pose{});
      ASSERT_TRUE(res) << "r " << r << " z " << z;
      EXPECT_NEAR(res->center_camera.z(), z, 0.003) << "r " << r << " z " << z;
      EXPECT_LT((res->center_camera - c).norm(), 0.004) << "r " << r << " z " << z;
      EXPECT_NEAR(res->observation.radius, r, 0.15 * r);
      // Without the correction the estimate would sit on the near surface, a radius short.
      EXPECT_NEAR(res->near_surface_depth, z - r, 0.01);
    }
  }
}

TEST(DepthCentroid, OffAxisSphereHasNoSizeOrDepthBias) {
  // Far off the optical axis a sphere's image is stretched along the line to the image centre, so
  // its disc is larger than f tan(alpha); taken as the apple's size that overstates the radius
  // (and so the centre depth) by several millimetres. Averaged over sub-pixel placements (the
  // box is quantised to whole pixels) the estimate must be unbiased to a millimetre.
  const CameraMount m = forwardMount();
  const DepthCentroid dc(m);
  for (const Eigen::Vector3d& c0 : {Eigen::Vector3d(0.40, 0.0, 1.3), Eigen::Vector3d(0.30, 0.12, 0.9)}) {
    const double r = 0.054;
    Eigen::Vector3d mean_err = Eigen::Vector3d::Zero();
    double mean_r_err = 0;
    const int n = 8;
    for (int k = 0; k < n; ++k) {
      // Steps of 1/8 px in u and 3/8 px in v, so that the box's quantisation phase varies.
      const Eigen::Vector3d c = c0 + Eigen::Vector3d(k / 8.0, ((3 * k) % 8) / 8.0, 0) * c0.z() / 307.5;
      services::FruitDetection det;
      const auto f = sphereFrame(m.intrinsics, c, r, c.z() + 0.4, 0, nullptr, &det);
      const auto res = dc.compute(f, det, services::Pose{});
      ASSERT_TRUE(res);
      mean_err += (res->center_camera - c) / n;
      mean_r_err += (res->observation.radius - r) / n;
    }
    EXPECT_LT(mean_err.norm(), 0.001) << "centre " << c0.transpose() << " bias " << mean_err.transpose();
    EXPECT_LT(std::abs(mean_r_err), 0.001) << "centre " << c0.transpose();
  }
}

TEST(DepthCentroid, PieceOfAHiddenAppleWidensItsCovariance) {
  // The same apple, whole and with only a 1 cm-radius patch of it showing (leaves over the rest):
  // the patch's sphere is too small for any apple, so its centre may be off by the shortfall and
  // its covariance must say so.
  const CameraMount m = forwardMount();
  const DepthCentroid dc(m);
  const Eigen::Vector3d c(0.05, 0.0, 0.8);
  services::FruitDetection det;
  auto f = sphereFrame(m.intrinsics, c, 0.05, 1.2, 0, nullptr, &det);
  const auto whole = dc.compute(f, det, services::Pose{});
  ASSERT_TRUE(whole);
  // A patch 4 px across at the apple's upper left, as the detector would box it.
  services::FruitDetection piece;
  piece.x_min = det.x_min + 6, piece.y_min = det.y_min + 6, piece.x_max = piece.x_min + 3,
  piece.y_max = piece.y_min + 3;
  piece.center_x = piece.x_min + 1.5, piece.center_y = piece.y_min + 1.5, piece.radius_px = 2.0;
  piece.confidence = 0.5;
  const auto part = dc.compute(f, piece, services::Pose{});
  ASSERT_TRUE(part);
  EXPECT_LT(part->observation.radius, 0.02);
  const double err = (part->center_camera - c).norm();
  const double sigma = std::sqrt(part->covariance_camera.trace());
  EXPECT_GT(err, 0.02);         // the patch really is a poor view of the apple ...
  EXPECT_GT(sigma, 0.5 * err);  // ... and the covariance admits it
  EXPECT_GT(sigma, 3.0 * std::sqrt(whole->covariance_camera.trace()));
  EXPECT_GT(part->observation.radius_sigma, 0.015);
}

TEST(DepthCentroid, SphereTooBigForAnAppleIsNone) {
  // A red disc 20 cm across 2.8 m away (a wall poster behind the rig) is no apple.
  const CameraMount m = forwardMount();
  const DepthCentroid dc(m);
  services::FruitDetection det;
  const auto f = sphereFrame(m.intrinsics, {0.3, 0.1, 2.8}, 0.2, 3.5, 0, nullptr, &det);
  std::string why;
  EXPECT_FALSE(dc.compute(f, det, services::Pose{}, nullptr, &why));
  EXPECT_NE(why.find("too big"), std::string::npos) << why;
  services::FruitDetection apple;
  const auto g = sphereFrame(m.intrinsics, {0.3, 0.1, 1.2}, 0.06, 1.6, 0, nullptr, &apple);
  EXPECT_TRUE(dc.compute(g, apple, services::Pose{}));  // the largest apple still is one
}

TEST(DepthCentroid, HolesFlyingPixelsAndBackgroundDoNotPullTheCentre) {
  const CameraMount m = forwardMount();
  const Eigen::Vector3d c(0.0, 0.0, 0.9);
  services::FruitDetection det;
  auto f = sphereFrame(m.intrinsics, c, 0.045, 1.2, 0, nullptr, &det);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int y = det.y_min; y <= det.y_max; ++y) {
    for (int x = det.x_min; x <= det.x_max; ++x) {
      float& d = f.depth.data[static_cast<std::size_t>(y * 320 + x)];
      const double p = u(rng);
      if (p < 0.2)
        d = 0.0f;  // holes
      else if (p < 0.3)
        d = static_cast<float>(0.86 + 0.3 * u(rng));  // flying pixels
    }
  }
  // A green leaf in front of a third of the apple, 4 cm before its surface.
  for (int y = det.y_min; y <= det.y_min + (det.y_max - det.y_min) / 3; ++y) {
    for (int x = det.x_min; x <= det.x_max; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * 320 + x);
      f.depth.data[i] = 0.815f;
      f.color.data[3 * i] = 50, f.color.data[3 * i + 1] = 120, f.color.data[3 * i + 2] = 40;
    }
  }
  const DepthCentroid dc(m);
  const auto res = dc.compute(f, det, services::Pose{});
  ASSERT_TRUE(res);
  EXPECT_LT((res->center_camera - c).norm(), 0.006);
}

TEST(DepthCentroid, CovarianceMatchesTheErrorUnderTheDepthNoiseModel) {
  // 3 cm at 1 m (the D435i-like model): normalised squared errors must average about 3.
  const CameraMount m = forwardMount();
  const DepthCentroid dc(m);
  std::mt19937 rng(21);
  double nees = 0, err = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const Eigen::Vector3d c(0.03, 0.02, 1.0);
    services::FruitDetection det;
    const auto f = sphereFrame(m.intrinsics, c, 0.04, 1.4, 0.03, &rng, &det);
    const auto res = dc.compute(f, det, services::Pose{});
    ASSERT_TRUE(res);
    const Eigen::Vector3d e = res->center_camera - c;
    nees += e.dot(res->covariance_camera.inverse() * e);
    err += e.norm();
  }
  nees /= trials;
  EXPECT_GT(nees, 0.5);
  EXPECT_LT(nees, 6.0);
  // One frame's centre is already far better than one pixel's 3 cm, from ~100 skin pixels.
  EXPECT_LT(err / trials, 0.01);
}

TEST(DepthCentroid, WorldFrameThroughTheVehiclePose) {
  const CameraMount m = forwardMount();
  const Eigen::Vector3d c(0.0, 0.0, 0.8);
  services::FruitDetection det;
  const auto f = sphereFrame(m.intrinsics, c, 0.04, 1.2, 0, nullptr, &det);
  services::Pose body;
  body.position = Eigen::Vector3d(1.0, 2.0, 1.2);
  body.orientation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());  // facing +y
  const auto res = DepthCentroid(m).compute(f, det, body);
  ASSERT_TRUE(res);
  // Camera 0.2 m ahead of the body (now +y) and 2 cm below; the apple 0.8 m further along +y.
  EXPECT_LT((res->observation.position - Eigen::Vector3d(1.0, 3.0, 1.18)).norm(), 0.004);
  // The camera's depth axis is now world +y, its x (right) world -x, its y (down) world -z.
  const Eigen::Matrix3d& cc = res->covariance_camera;
  const Eigen::Matrix3d& cw = res->observation.covariance;
  EXPECT_NEAR(cw(1, 1), cc(2, 2), 1e-12);
  EXPECT_NEAR(cw(0, 0), cc(0, 0), 1e-12);
  EXPECT_NEAR(cw(2, 2), cc(1, 1), 1e-12);
}

TEST(DepthCentroid, TooFewPixelsIsNoneWithAReason) {
  const CameraMount m = forwardMount();
  services::FruitDetection det;
  auto f = sphereFrame(m.intrinsics, {0, 0, 1.0}, 0.04, 1.4, 0, nullptr, &det);
  for (float& d : f.depth.data) d = 0.0f;
  std::string why;
  EXPECT_FALSE(DepthCentroid(m).compute(f, det, services::Pose{}, nullptr, &why));
  EXPECT_NE(why.find("depth pixels"), std::string::npos) << why;
}

TEST(DepthCentroid, RenderedAppleInTheSimulator) {
  testing::RigScene scene;
  scene.hideApples();
  scene.placeInView(0, {0.05, 0.02, 0.7});
  const auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 1u);
  const auto& g = f.labels.boxes[0];
  services::FruitDetection det;
  det.x_min = g.x_min, det.y_min = g.y_min, det.x_max = g.x_max, det.y_max = g.y_max;
  const auto res = DepthCentroid(scene.mount()).compute(f, det, scene.body);
  ASSERT_TRUE(res);
  EXPECT_LT((res->observation.position - scene.world.apples()[0].center).norm(), 0.02);
}

}  // namespace
}  // namespace dronebee::perception
