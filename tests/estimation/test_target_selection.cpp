// Target selection policies and the OctoMap clearance / line-of-sight checks against a known map.
#include <gtest/gtest.h>

#include "estimation/fruit_map_service.hpp"
#include "estimation/rig_occupancy.hpp"
#include "estimation/target_selection.hpp"

namespace dronebee::estimation {
namespace {

using services::FruitInstance;
using services::FruitState;
using services::TargetQuery;

FruitInstance apple(int id, double x, double y, double z, FruitState s = FruitState::kSeen) {
  FruitInstance i;
  i.id = id;
  i.position = Eigen::Vector3d(x, y, z);
  i.radius = 0.04;
  i.confirmed = true;
  i.observations = 10;
  i.state = s;
  return i;
}

TargetQuery queryAt(const std::string& policy) {
  TargetQuery q;
  q.policy = policy;
  q.vehicle = Eigen::Vector3d(0.8, 0.0, 1.0);
  q.viewpoint = Eigen::Vector3d(1.0, 0.0, 0.98);
  return q;
}

// A row along the rig (x = 1.8), facing +x: +y is left.
const std::vector<FruitInstance> kRow = {apple(1, 1.8, 0.40, 1.20), apple(2, 1.8, 0.05, 1.05),
                                         apple(3, 1.8, -0.30, 0.85), apple(4, 1.7, -0.60, 1.30)};

TEST(TargetSelection, PoliciesRankByName) {
  EXPECT_EQ(selectTarget(kRow, queryAt("nearest"), nullptr), 2);
  EXPECT_EQ(selectTarget(kRow, queryAt("lowest_first"), nullptr), 3);
  EXPECT_EQ(selectTarget(kRow, queryAt("left_to_right"), nullptr), 1);
  // Facing -x (turned around), left is -y.
  TargetQuery back = queryAt("left_to_right");
  back.yaw = M_PI;
  EXPECT_EQ(selectTarget(kRow, back, nullptr), 4);
}

TEST(TargetSelection, SkipsHarvestedUnconfirmedAndUnreachable) {
  std::vector<FruitInstance> row = kRow;
  row[1].state = FruitState::kGrasped;  // 2 taken
  row[2].confirmed = false;             // 3 not trusted yet
  row[3].state = FruitState::kFailed;   // 4 failed before
  EXPECT_EQ(selectTarget(row, queryAt("nearest"), nullptr), 1);
  TargetQuery q = queryAt("nearest");
  q.max_height = 1.1;  // 1 too high now
  EXPECT_EQ(selectTarget(row, q, nullptr), std::nullopt);
  q = queryAt("nearest");
  q.max_range = 0.5;
  EXPECT_EQ(selectTarget(kRow, q, nullptr), std::nullopt);
}

TEST(TargetSelection, UnknownPolicyIsAClearError) {
  try {
    selectTarget(kRow, queryAt("random"), nullptr);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lowest_first"), std::string::npos) << e.what();
  }
  EXPECT_THROW(selectTarget({}, queryAt("random"), nullptr), std::invalid_argument);
}

// Known map: a leaf (5 x 5 cm, 2 cm thick) hanging 10 cm in front of apple 2, nothing else.
RigOccupancy leafInFrontOfApple2() {
  RigOccupancy occ;
  std::vector<Eigen::Vector3d> leaf;
  for (double y = -0.02; y <= 0.121; y += 0.01) {
    for (double z = 1.0; z <= 1.101; z += 0.01) leaf.emplace_back(1.70, y, z);
  }
  occ.insertPoints(leaf, Eigen::Vector3d(1.0, 0.05, 1.05));
  return occ;
}

TEST(RigOccupancy, ClearanceAgainstAKnownMap) {
  const RigOccupancy occ = leafInFrontOfApple2();
  EXPECT_FALSE(occ.empty());
  EXPECT_TRUE(occ.isOccupied({1.70, 0.05, 1.05}));
  EXPECT_FALSE(occ.isOccupied({1.40, 0.05, 1.05}));  // carved free by the rays
  const Eigen::Vector3d a2(1.8, 0.05, 1.05), a3(1.8, -0.30, 0.85);
  const Eigen::Vector3d from(1.0, 0.05, 1.05);
  // Straight through the leaf: blocked at any clearance.
  EXPECT_FALSE(occ.isSegmentClear(from, a2, 0.0, a2, 0.05));
  // 20 cm to the side of the leaf: clear for a 5 cm jaw, not for a 25 cm one.
  const Eigen::Vector3d side(1.8, -0.15, 1.05);
  EXPECT_TRUE(occ.isSegmentClear(Eigen::Vector3d(1.0, -0.15, 1.05), side, 0.05, side, 0.05));
  EXPECT_FALSE(occ.isSegmentClear(Eigen::Vector3d(1.0, -0.15, 1.05), side, 0.25, side, 0.05));
  // The apple's own voxels never block its approach.
  RigOccupancy own;
  own.insertPoints({a3 + Eigen::Vector3d(-0.04, 0, 0)}, from);
  EXPECT_TRUE(own.isSegmentClear(from, a3, 0.03, a3, 0.06));
  EXPECT_FALSE(own.isSegmentClear(from, a3, 0.03, a3, 0.0));
}

TEST(TargetSelection, LineOfSightThroughTheOccupancyDropsAHiddenApple) {
  const RigOccupancy occ = leafInFrontOfApple2();
  TargetQuery q = queryAt("nearest");
  q.viewpoint = Eigen::Vector3d(1.0, 0.05, 1.05);
  q.depth_noise_coeff = 0.0;  // exact geometry: no slack for depth noise
  EXPECT_FALSE(isCandidate(kRow[1], q, &occ));
  EXPECT_EQ(selectTarget(kRow, q, &occ), 3);  // next nearest that can be seen
  q.require_line_of_sight = false;
  EXPECT_EQ(selectTarget(kRow, q, &occ), 2);
}

TEST(TargetSelection, OccupancyWithinTheDepthNoiseOfTheAppleIsTheAppleItself) {
  // Depth of sigma 0.03 d^2 = 9.7 cm at 1.8 m (2 sigma: 19 cm) smears the apple's own surface towards the camera:
  // voxels 18 cm in front of its centre are the apple, not a leaf, unless the noise is ignored.
  RigOccupancy occ;
  std::vector<Eigen::Vector3d> smear;
  for (double y = 0.0; y <= 0.101; y += 0.01)
    for (double z = 1.0; z <= 1.101; z += 0.01) smear.emplace_back(1.62, y, z);
  occ.insertPoints(smear, Eigen::Vector3d(0.0, 0.05, 1.05));
  TargetQuery q = queryAt("nearest");
  q.viewpoint = Eigen::Vector3d(0.0, 0.05, 1.05);
  EXPECT_TRUE(isCandidate(kRow[1], q, &occ));
  q.depth_noise_coeff = 0.0;
  EXPECT_FALSE(isCandidate(kRow[1], q, &occ));
}

TEST(FruitMapService, ApproachCheckUsesTheTargetsFusedPosition) {
  FruitMapParams p;
  p.confirm_observations = 1;
  OccupancyParams op;
  op.pixel_stride = 1;
  FruitMapService svc(p, op);
  services::FruitObservation o;
  o.position = Eigen::Vector3d(1.8, 0.05, 1.05);
  o.radius = 0.04;
  const int id = svc.update({o}, 0).at(0);
  // Leaf in front, inserted from depth as the camera sees it.
  services::CameraIntrinsics k{32, 24, 60.0, 60.0, 15.5, 11.5, 0, 0, 0, 0, 0};
  services::DepthImage d;
  d.width = 32;
  d.height = 24;
  d.data.assign(32 * 24, 0.0f);
  for (int y = 6; y < 18; ++y) {  // a 14 x 14 cm leaf 70 cm ahead
    for (int x = 10; x < 22; ++x) d.data[static_cast<std::size_t>(y * 32 + x)] = 0.7f;
  }
  services::Pose cam;  // optical z forward = world +x, x right = -y, y down = -z
  cam.position = Eigen::Vector3d(1.0, 0.05, 1.05);
  Eigen::Matrix3d r;
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  cam.orientation = Eigen::Quaterniond(r);
  svc.integrateDepth(d, k, cam);
  EXPECT_TRUE(svc.occupancy().isOccupied({1.7, 0.05, 1.05}));
  EXPECT_FALSE(svc.isApproachClear(id, cam.position, 0.03));
  EXPECT_TRUE(svc.isApproachClear(id, Eigen::Vector3d(1.8, 0.05, 1.5), 0.03));  // from above
  EXPECT_FALSE(svc.isApproachClear(id + 1, cam.position, 0.03));
}

}  // namespace
}  // namespace dronebee::estimation
