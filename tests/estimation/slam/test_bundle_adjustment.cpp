// Local bundle adjustment on a synthetic map: from perturbed poses and points it returns to the
// truth, the keyframes outside the window (and those named fixed) do not move, it is the same
// bit for bit when run again, and observations made wrong are erased as outliers.
#include <gtest/gtest.h>

#include <random>

#include "estimation/slam/bundle_adjustment.hpp"
#include "synthetic_scene.hpp"

namespace dronebee::estimation::slam {
namespace {

using testing::cameraAt;
using testing::perturbation;
using testing::randomPoints;
using testing::rotationError;
using testing::syntheticCamera;

struct SyntheticMap {
  RectifiedGeometry cam = syntheticCamera();
  Map map;
  std::vector<Eigen::Isometry3d> true_poses;
  std::vector<Eigen::Vector3d> true_points;  // by point id
};

/// Five keyframes 10 cm apart along x, each observing (stereo, every fourth left-only) the
/// points it sees; one feature per observation, at the exact projection.
SyntheticMap makeMap(std::uint32_t seed) {
  SyntheticMap s;
  std::mt19937 rng(seed);
  const std::vector<Eigen::Vector3d> points = randomPoints(300, rng);
  for (int k = 0; k < 5; ++k) s.true_poses.push_back(cameraAt(Eigen::Vector3d(0.1 * k, 0.0, 0.02 * k), 0.02 * k));
  std::vector<std::vector<std::pair<int, Eigen::Vector3d>>> seen(5);  // per kf: (point, u v ur)
  for (int k = 0; k < 5; ++k) {
    Frame f;
    f.stamp = k;
    for (std::size_t p = 0; p < points.size(); ++p) {
      double u, v, ur;
      if (!projectStereo(s.cam, s.true_poses[static_cast<std::size_t>(k)] * points[p], u, v, ur)) continue;
      if (u < 0 || v < 0 || u > s.cam.width - 1 || v > s.cam.height - 1) continue;
      Feature feat;
      feat.x = static_cast<float>(u);
      feat.y = static_cast<float>(v);
      f.features.features.push_back(feat);
      f.features.descriptors.emplace_back();
      const bool stereo = p % 4 != 3;
      f.right_x.push_back(stereo ? static_cast<float>(ur) : -1.0f);
      f.depth.push_back(stereo ? static_cast<float>((s.true_poses[static_cast<std::size_t>(k)] * points[p]).z())
                               : 0.0f);
      f.points.push_back(-1);
      seen[static_cast<std::size_t>(k)].emplace_back(static_cast<int>(p), Eigen::Vector3d(u, v, ur));
    }
    s.map.addKeyFrame(s.true_poses[static_cast<std::size_t>(k)], f);
  }
  std::vector<int> id_of(points.size(), -1);
  for (int k = 0; k < 5; ++k) {
    const auto& list = seen[static_cast<std::size_t>(k)];
    for (std::size_t i = 0; i < list.size(); ++i) {
      const int p = list[i].first;
      if (id_of[static_cast<std::size_t>(p)] < 0) {
        id_of[static_cast<std::size_t>(p)] =
            s.map.addPoint(points[static_cast<std::size_t>(p)], k, static_cast<int>(i));
        s.true_points.push_back(points[static_cast<std::size_t>(p)]);
      } else {
        s.map.addObservation(id_of[static_cast<std::size_t>(p)], k, static_cast<int>(i));
      }
    }
  }
  return s;
}

/// Keyframes 2..4 and every point moved off the truth.
void perturb(SyntheticMap& s, std::uint32_t seed) {
  for (int k = 2; k < 5; ++k) s.map.keyFrame(k).T_cw = perturbation(0.01 * k, 0.02) * s.map.keyFrame(k).T_cw;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 0.02);
  for (int p = 0; p < s.map.pointCount(); ++p) s.map.point(p).position += Eigen::Vector3d(n(rng), n(rng), n(rng));
}

TEST(BundleAdjustment, PerturbedPosesAndPointsReturnToTheTruthWithTheOldKeyFramesFixed) {
  SyntheticMap s = makeMap(5);
  perturb(s, 6);
  const Eigen::Isometry3d kf0 = s.map.keyFrame(0).T_cw, kf1 = s.map.keyFrame(1).T_cw;
  BundleAdjustmentParams params;
  params.iterations = 30;
  const BundleAdjustmentStats st = bundleAdjust(s.map, {2, 3, 4}, {}, s.cam, params);
  EXPECT_EQ(st.keyframes, 3);
  EXPECT_EQ(st.fixed, 2);  // keyframes 0 and 1 see the window's points
  EXPECT_EQ(st.outliers, 0);
  EXPECT_LT(st.final_cost, 1e-6 * st.initial_cost);
  EXPECT_TRUE(s.map.keyFrame(0).T_cw.isApprox(kf0, 0.0));
  EXPECT_TRUE(s.map.keyFrame(1).T_cw.isApprox(kf1, 0.0));
  for (int k = 2; k < 5; ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_LT((s.map.keyFrame(k).centre() - s.true_poses[i].inverse().translation()).norm(), 1e-5) << k;
    EXPECT_LT(rotationError(s.map.keyFrame(k).T_cw, s.true_poses[i]), 1e-6) << k;
  }
  // The window's points (those only keyframes 0 and 1 see are not in the problem).
  double worst = 0;
  int optimised = 0;
  for (int p = 0; p < s.map.pointCount(); ++p) {
    const auto& obs = s.map.point(p).observations;
    if (obs.lower_bound(2) == obs.end()) continue;
    ++optimised;
    worst = std::max(worst, (s.map.point(p).position - s.true_points[static_cast<std::size_t>(p)]).norm());
  }
  EXPECT_EQ(optimised, st.points);
  EXPECT_LT(worst, 1e-4);
}

TEST(BundleAdjustment, RunsTheSameBitForBit) {
  SyntheticMap a = makeMap(7), b = makeMap(7);
  perturb(a, 8);
  perturb(b, 8);
  bundleAdjust(a.map, {2, 3, 4}, {}, a.cam, {});
  bundleAdjust(b.map, {2, 3, 4}, {}, b.cam, {});
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(a.map.keyFrame(k).T_cw.isApprox(b.map.keyFrame(k).T_cw, 0.0));
  for (int p = 0; p < a.map.pointCount(); ++p) EXPECT_EQ(a.map.point(p).position, b.map.point(p).position);
}

TEST(BundleAdjustment, AWholeWindowKeepsItsFirstKeyFrameOrTheNamedOnesFixed) {
  SyntheticMap s = makeMap(9);
  perturb(s, 10);
  const Eigen::Isometry3d kf0 = s.map.keyFrame(0).T_cw;
  const BundleAdjustmentStats st = bundleAdjust(s.map, {0, 1, 2, 3, 4}, {}, s.cam, {});
  EXPECT_EQ(st.fixed, 1);
  EXPECT_TRUE(s.map.keyFrame(0).T_cw.isApprox(kf0, 0.0));
  const Eigen::Isometry3d kf1 = s.map.keyFrame(1).T_cw;
  EXPECT_EQ(bundleAdjust(s.map, {0, 1, 2, 3, 4}, {0, 1}, s.cam, {}).fixed, 2);
  EXPECT_TRUE(s.map.keyFrame(1).T_cw.isApprox(kf1, 0.0));
}

TEST(BundleAdjustment, WrongObservationsAreErasedAsOutliers) {
  SyntheticMap s = makeMap(11);
  // Ten of keyframe 3's features moved 30 px, of points three or more keyframes see: those
  // points stay where the others put them.
  int moved = 0;
  Frame& f = s.map.keyFrame(3).frame;
  for (std::size_t i = 0; i < f.size() && moved < 10; i += 7) {
    if (f.points[i] < 0 || s.map.point(f.points[i]).observations.size() < 3) continue;
    f.features.features[i].x += 30.0f;
    ++moved;
  }
  ASSERT_EQ(moved, 10);
  const int before = static_cast<int>(s.map.pointsOf(3).size());
  const BundleAdjustmentStats st = bundleAdjust(s.map, {2, 3, 4}, {}, s.cam, {});
  EXPECT_EQ(st.outliers, 10);
  EXPECT_EQ(static_cast<int>(s.map.pointsOf(3).size()), before - 10);
}

}  // namespace
}  // namespace dronebee::estimation::slam
