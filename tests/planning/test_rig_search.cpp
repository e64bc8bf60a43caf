// The rig search on the paper's rig and camera (320x240 colour, fx 307.5, pitched 5 deg down,
// 0.20 m ahead of the centre; the arm to the jaw at 0.84 m): what one hover point sees, and how
// the next-best-view search covers the rest.
#include <cmath>

#include <gtest/gtest.h>

#include "planning/rig_coverage.hpp"
#include "planning/rig_search_planner.hpp"
#include "planning/view_model.hpp"

namespace dronebee::planning {
namespace {

constexpr double kDeg = M_PI / 180.0;

ViewModelParams paperCamera() {
  ViewModelParams p;
  p.intrinsics.width = 320;
  p.intrinsics.height = 240;
  p.intrinsics.fx = p.intrinsics.fy = 307.5;
  p.intrinsics.cx = 159.5;
  p.intrinsics.cy = 119.5;
  p.camera_body = Eigen::Vector3d(0.20, 0.0, -0.02);
  p.body_to_camera = forwardLookingCamera(5.0 * kDeg);
  return p;
}

services::Pose at(double x, double y, double z, double yaw = 0.0) {
  services::Pose p;
  p.position = Eigen::Vector3d(x, y, z);
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

TEST(SegmentDistance, ParallelCrossingAndEndpointCases) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), x = Eigen::Vector3d::UnitX();
  EXPECT_NEAR(segmentDistance(o, x, Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 1, 0)), 1.0, 1e-12);       // parallel
  EXPECT_NEAR(segmentDistance(o, x, Eigen::Vector3d(0.5, -1, 2), Eigen::Vector3d(0.5, 1, 2)), 2.0, 1e-12);  // skew
  EXPECT_NEAR(segmentDistance(o, x, Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(4, 0, 0)), 2.0, 1e-12);       // collinear
  EXPECT_NEAR(segmentDistance(o, o, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 1)), 1.0, 1e-12);       // points
}

TEST(ViewModel, FrustumRangeAndTheArm) {
  const ViewModel view(paperCamera());
  const services::Pose hover = at(0.0, 0.0, 1.0);
  // Beside the arm, on the face 1.8 m ahead: seen.
  EXPECT_TRUE(view.sees(hover, Eigen::Vector3d(1.75, 0.5, 1.1)));
  // Straight behind the jaw (the arm's line of sight): hidden.
  EXPECT_FALSE(view.sees(hover, Eigen::Vector3d(1.75, 0.0, 0.9)));
  // Outside the 55 deg field of view, and behind the camera.
  EXPECT_FALSE(view.sees(hover, Eigen::Vector3d(1.75, 1.1, 1.1)));
  EXPECT_FALSE(view.sees(hover, Eigen::Vector3d(-1.0, 0.0, 1.0)));
  // Beyond the range band.
  EXPECT_FALSE(view.sees(hover, Eigen::Vector3d(3.5, 0.3, 1.1)));
  // The model turns with the vehicle: facing away, the face is not seen.
  EXPECT_FALSE(view.sees(at(0.0, 0.0, 1.0, M_PI), Eigen::Vector3d(1.75, 0.5, 1.1)));
}

TEST(RigCoverage, OneHoverPointSeesPartOfThePapersRegion) {
  const ViewModel view(paperCamera());
  RigCoverage coverage(services::RigRegion{});
  EXPECT_EQ(coverage.cellCount(), 44 * 14);  // 2.20 m x 0.70 m in 5 cm cells
  const int added = coverage.observe(view, at(0.0, 0.0, 1.0));
  EXPECT_EQ(added, coverage.seenCount());
  EXPECT_GT(coverage.fraction(), 0.4);
  EXPECT_LT(coverage.fraction(), 0.9);  // the region is wider than the view at 1.6 m
  EXPECT_TRUE(coverage.seenAt(0.5, 1.1));
  EXPECT_FALSE(coverage.seenAt(1.05, 1.1));                 // the region's side, outside the view
  EXPECT_FALSE(coverage.seenAt(0.0, 0.85));                 // behind the arm
  EXPECT_FALSE(coverage.seenAt(3.0, 1.1));                  // outside the region
  EXPECT_EQ(coverage.observe(view, at(0.0, 0.0, 1.0)), 0);  // the same view adds nothing
  EXPECT_EQ(coverage.gain(view, at(0.0, 0.0, 1.0)), 0);
  EXPECT_GT(coverage.gain(view, at(0.0, 0.8, 1.0)), 0);
}

TEST(RigSearchPlanner, CoversThePapersRegionInAFewViewsWithinTheAltitudeBand) {
  RigSearchPlanner planner{ViewModel(paperCamera())};
  services::SearchParams params;
  params.standoff = 1.8;
  params.altitude_min = 0.9;
  params.altitude_max = 1.3;
  planner.configure(services::RigRegion{}, params);
  services::Pose here = at(0.0, 0.0, 1.0);
  int flights = 0;
  double last = 0.0;
  for (; flights < 10; ++flights) {
    planner.observeFrom(here);
    const services::SearchStatus s = planner.status();
    EXPECT_GT(s.coverage, last);  // every view adds
    last = s.coverage;
    const auto next = planner.nextViewpoint(here);
    if (!next) break;
    EXPECT_NEAR(next->position.x(), 0.0, 1e-9);
    EXPECT_GE(next->position.z(), 0.9 - 1e-9);
    EXPECT_LE(next->position.z(), 1.3 + 1e-9);
    here = at(next->position.x(), next->position.y(), next->position.z(), next->yaw);
  }
  const services::SearchStatus s = planner.status();
  EXPECT_EQ(s.ended, "covered");
  EXPECT_TRUE(s.complete());
  EXPECT_GE(s.coverage, 0.95);
  EXPECT_GE(flights, 1);
  EXPECT_LE(flights, 4);
  EXPECT_EQ(s.views, flights + 1);
}

TEST(RigSearchPlanner, OneViewIsThePapersSingleHoverPoint) {
  RigSearchPlanner planner{ViewModel(paperCamera())};
  services::SearchParams params;
  params.max_views = 1;
  planner.configure(services::RigRegion{}, params);
  planner.observeFrom(at(0.0, 0.0, 1.0));
  EXPECT_FALSE(planner.nextViewpoint(at(0.0, 0.0, 1.0)));
  EXPECT_EQ(planner.status().ended, "view limit");
  EXPECT_LT(planner.status().coverage, 0.95);
}

TEST(RigSearchPlanner, ARegionOutOfReachEndsWithNothingMoreToSee) {
  RigSearchPlanner planner{ViewModel(paperCamera())};
  services::SearchParams params;
  params.standoff = 4.0;  // beyond the camera's 2.5 m range band
  planner.configure(services::RigRegion{}, params);
  planner.observeFrom(at(-2.2, 0.0, 1.0));
  EXPECT_FALSE(planner.nextViewpoint(at(-2.2, 0.0, 1.0)));
  EXPECT_EQ(planner.status().ended, "nothing more to see");
  EXPECT_DOUBLE_EQ(planner.status().coverage, 0.0);
}

TEST(RigSearchPlanner, ConfiguringTheSameSearchKeepsProgressAnotherStartsOver) {
  RigSearchPlanner planner{ViewModel(paperCamera())};
  EXPECT_FALSE(planner.status().started);
  EXPECT_FALSE(planner.nextViewpoint(at(0, 0, 1)));  // not configured: nothing to search
  planner.configure(services::RigRegion{}, {});
  planner.observeFrom(at(0.0, 0.0, 1.0));
  const double seen = planner.status().coverage;
  planner.configure(services::RigRegion{}, {});
  EXPECT_DOUBLE_EQ(planner.status().coverage, seen);
  EXPECT_EQ(planner.status().views, 1);
  services::RigRegion other;
  other.y_max = 2.0;
  planner.configure(other, {});
  EXPECT_DOUBLE_EQ(planner.status().coverage, 0.0);
  EXPECT_EQ(planner.status().views, 0);
}

}  // namespace
}  // namespace dronebee::planning
