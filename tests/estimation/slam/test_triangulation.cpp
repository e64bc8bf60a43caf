// Triangulation between two keyframes: features without stereo depth seen from two poses become
// points at their true positions; a match off the epipolar line, or one with too little
// parallax, is not made.
#include <gtest/gtest.h>

#include <random>

#include "estimation/slam/triangulation.hpp"
#include "synthetic_scene.hpp"

namespace dronebee::estimation::slam {
namespace {

using testing::cameraAt;
using testing::randomPoints;
using testing::syntheticCamera;

struct TwoViews {
  RectifiedGeometry cam = syntheticCamera();
  Map map;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> point_of;  // per keyframe, per feature: the true point's index
};

/// Two keyframes `baseline` m apart seeing random points (left-only features, exact pixels);
/// each point has its own random descriptor, the same in both views.
TwoViews makeViews(double baseline, std::uint32_t seed) {
  TwoViews s;
  std::mt19937 rng(seed);
  s.points = randomPoints(200, rng);
  std::vector<Descriptor> descriptors(s.points.size());
  for (Descriptor& d : descriptors)
    for (auto& word : d.bits) word = (static_cast<std::uint64_t>(rng()) << 32) | rng();
  const Eigen::Isometry3d poses[2] = {cameraAt(Eigen::Vector3d::Zero(), 0.0),
                                      cameraAt(Eigen::Vector3d(baseline, 0.02, 0.05), -0.03)};
  for (const Eigen::Isometry3d& pose : poses) {
    Frame f;
    std::vector<int> owner;
    for (std::size_t p = 0; p < s.points.size(); ++p) {
      double u, v, ur;
      if (!projectStereo(s.cam, pose * s.points[p], u, v, ur)) continue;
      if (u < 0 || v < 0 || u > s.cam.width - 1 || v > s.cam.height - 1) continue;
      Feature feat;
      feat.x = static_cast<float>(u);
      feat.y = static_cast<float>(v);
      f.features.features.push_back(feat);
      f.features.descriptors.push_back(descriptors[p]);
      f.right_x.push_back(-1.0f);
      f.depth.push_back(0.0f);
      f.points.push_back(-1);
      owner.push_back(static_cast<int>(p));
    }
    s.map.addKeyFrame(pose, f);
    s.point_of.push_back(owner);
  }
  return s;
}

TEST(Triangulation, TwoViewsGiveThePointsWhereTheyAre) {
  TwoViews s = makeViews(0.4, 1);
  const std::vector<int> made = triangulateBetween(s.map, 0, 1, s.cam, TriangulationParams{});
  ASSERT_GT(made.size(), 100u);
  for (const int id : made) {
    const MapPoint& p = s.map.point(id);
    ASSERT_EQ(p.observations.size(), 2u);
    const int feature0 = p.observations.at(0), feature1 = p.observations.at(1);
    const int truth = s.point_of[0][static_cast<std::size_t>(feature0)];
    EXPECT_EQ(s.point_of[1][static_cast<std::size_t>(feature1)], truth);               // the right pair
    EXPECT_LT((p.position - s.points[static_cast<std::size_t>(truth)]).norm(), 1e-4);  // pixels are floats
  }
  // A second pass has nothing left to make: every matched feature now observes a point.
  EXPECT_TRUE(triangulateBetween(s.map, 0, 1, s.cam, TriangulationParams{}).empty());
}

TEST(Triangulation, OffTheEpipolarLineOrWithoutParallaxNothingIsMade) {
  TwoViews s = makeViews(0.4, 2);
  for (Feature& f : s.map.keyFrame(1).frame.features.features) f.y += 6.0f;  // the pair no longer agrees
  EXPECT_TRUE(triangulateBetween(s.map, 0, 1, s.cam, TriangulationParams{}).empty());
  TwoViews narrow = makeViews(0.4, 3);
  TriangulationParams strict;
  strict.min_parallax_deg = 30.0;  // no point here is seen under 30 degrees
  EXPECT_TRUE(triangulateBetween(narrow.map, 0, 1, narrow.cam, strict).empty());
}

}  // namespace
}  // namespace dronebee::estimation::slam
