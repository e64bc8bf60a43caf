// The fruit instance map: association and fusion with known noise, pruning of unconfirmed
// instances, duplicate merging, state marks and the save/load round trip.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "estimation/fruit_instance_map.hpp"
#include "estimation/fruit_map_io.hpp"
#include "estimation/fruit_map_service.hpp"

namespace dronebee::estimation {
namespace {

using services::FruitInstance;
using services::FruitObservation;
using services::FruitState;

constexpr services::Nanoseconds kFrame = 33'333'333;  // 30 Hz

FruitObservation observe(const Eigen::Vector3d& truth, double sigma, std::mt19937& rng, services::Nanoseconds stamp,
                         double radius = 0.04) {
  std::normal_distribution<double> n(0.0, sigma);
  FruitObservation o;
  o.stamp = stamp;
  o.position = truth + Eigen::Vector3d(n(rng), n(rng), n(rng));
  o.covariance = Eigen::Matrix3d::Identity() * sigma * sigma;
  o.radius = radius;
  return o;
}

TEST(FruitInstanceMap, FusionOfRepeatedSightingsBeatsOneAndMatchesTheKalmanBound) {
  // 3 apples, 60 frames of 3 cm noise each (a single depth reading at 1 m). The fused error must
  // shrink like sigma / sqrt(n), up to the random walk the map adds for sway.
  const std::vector<Eigen::Vector3d> truth = {{1.8, -0.5, 1.0}, {1.8, 0.0, 1.1}, {1.8, 0.5, 0.9}};
  std::mt19937 rng(7);
  FruitMapParams p;
  p.random_walk = 0.0;
  p.min_sigma = 0.0;
  p.robust_chi2 = std::numeric_limits<double>::infinity();  // the plain Kalman update
  FruitInstanceMap map(p);
  const double sigma = 0.03;
  for (int f = 0; f < 60; ++f) {
    std::vector<FruitObservation> obs;
    for (const auto& t : truth) obs.push_back(observe(t, sigma, rng, f * kFrame));
    const auto ids = map.update(obs, f * kFrame);
    ASSERT_EQ(ids.size(), 3u);
    EXPECT_NE(ids[0], ids[1]);
    EXPECT_NE(ids[1], ids[2]);
  }
  const auto inst = map.confirmed();
  ASSERT_EQ(inst.size(), 3u);
  for (const FruitInstance& i : inst) {
    double best = 1e9;
    for (const auto& t : truth) best = std::min(best, (i.position - t).norm());
    EXPECT_LT(best, 4.0 * sigma / std::sqrt(60.0)) << "instance " << i.id;  // ~3 sigma of |3-D|
    EXPECT_EQ(i.observations, 60);
    EXPECT_NEAR(std::sqrt(i.covariance(0, 0)), sigma / std::sqrt(60.0), 1e-9);
    EXPECT_EQ(i.first_seen, 0);
    EXPECT_EQ(i.last_seen, 59 * kFrame);
  }
}

TEST(FruitInstanceMap, GateKeepsNeighbouringApplesApartAndOneToOnePerFrame) {
  // Two apples 10 cm apart (touching 4 cm apples leave 2 cm between skins), noise 1 cm.
  std::mt19937 rng(3);
  FruitInstanceMap map;
  const Eigen::Vector3d a(1.8, 0.0, 1.0), b(1.8, 0.10, 1.0);
  for (int f = 0; f < 30; ++f) {
    map.update({observe(a, 0.01, rng, f * kFrame), observe(b, 0.01, rng, f * kFrame)}, f * kFrame);
  }
  ASSERT_EQ(map.confirmed().size(), 2u);
  for (const FruitInstance& i : map.confirmed()) {
    EXPECT_LT(std::min((i.position - a).norm(), (i.position - b).norm()), 0.01);
    EXPECT_EQ(i.observations, 30);
  }
}

TEST(FruitInstanceMap, FusedEstimateKeepsALongMemoryWithTheDefaultParameters) {
  // 10 s of 3 cm sightings at 30 Hz: the map must average them all (the pose drift the random
  // walk stands for is millimetres over such a pass), not just the last few frames.
  std::mt19937 rng(21);
  FruitInstanceMap map;
  const Eigen::Vector3d a(1.8, 0.0, 1.0);
  double single = 0;
  const int n = 300;
  for (int f = 0; f < n; ++f) {
    const FruitObservation o = observe(a, 0.03, rng, f * kFrame);
    single += (o.position - a).norm() / n;
    map.update({o}, f * kFrame);
  }
  ASSERT_EQ(map.confirmed().size(), 1u);
  // A moving average of k frames would leave about single / sqrt(k); all 300 give ~single / 17.
  EXPECT_LT((map.confirmed()[0].position - a).norm(), single / 6.0);
}

TEST(FruitInstanceMap, RobustWeightingLimitsTheDragOfARunOfBiasedSightings) {
  // 5 s of good sightings, then 1 s of sightings 5 cm off that claim 1 cm (an apple sliding
  // behind the arm: the disc of what shows is a poor guess). With the plain Kalman update they
  // drag the instance (whose memory is about a second under the default random walk) towards
  // them; weighted down by how far outside the covariances they fall, markedly less.
  auto drag = [](double robust_chi2) {
    std::mt19937 rng(8);
    FruitMapParams p;
    p.robust_chi2 = robust_chi2;
    FruitInstanceMap map(p);
    const Eigen::Vector3d a(1.8, 0.0, 1.0);
    int f = 0;
    for (; f < 150; ++f) map.update({observe(a, 0.01, rng, f * kFrame)}, f * kFrame);
    for (; f < 180; ++f) map.update({observe(a + Eigen::Vector3d(0, 0.05, 0), 0.01, rng, f * kFrame)}, f * kFrame);
    EXPECT_EQ(map.confirmed().size(), 1u);
    return map.confirmed().empty() ? 1.0 : (map.confirmed()[0].position - a).norm();
  };
  const double plain = drag(std::numeric_limits<double>::infinity());
  const double robust = drag(FruitMapParams{}.robust_chi2);
  EXPECT_GT(plain, 0.025);
  EXPECT_LT(robust, 0.6 * plain);  // Huber: each weighs chi2_95 / m^2 of a plain sighting
}

TEST(FruitInstanceMap, SecondPieceOfAnAppleInOneFrameJoinsItsInstance) {
  // A leaf splits an apple (r 5 cm) into a big blob and a small patch; each frame brings both, and
  // a neighbouring apple 11 cm away. The patch's sphere (r 1.5 cm) sits 3.5 cm off the centre
  // with a covariance widened by its shortfall below the smallest apple: it must join its
  // apple's instance (not start a duplicate) and not shrink its radius; the neighbour stays apart.
  std::mt19937 rng(13);
  FruitInstanceMap map;
  const Eigen::Vector3d a(1.8, 0.0, 1.0), b(1.8, 0.11, 1.0);
  for (int f = 0; f < 60; ++f) {
    FruitObservation whole = observe(a, 0.005, rng, f * kFrame, 0.05);
    whole.radius_sigma = 0.002;
    FruitObservation patch = observe(a + Eigen::Vector3d(-0.02, -0.025, 0.015), 0.003, rng, f * kFrame, 0.015);
    patch.covariance = Eigen::Matrix3d::Identity() * 0.02 * 0.02;
    patch.radius_sigma = 0.017;
    FruitObservation next = observe(b, 0.005, rng, f * kFrame, 0.05);
    next.radius_sigma = 0.002;
    const auto ids = map.update({whole, patch, next}, f * kFrame);
    EXPECT_EQ(ids[0], ids[1]) << "frame " << f;
    EXPECT_NE(ids[0], ids[2]) << "frame " << f;
  }
  ASSERT_EQ(map.confirmed().size(), 2u);
  for (const FruitInstance& i : map.confirmed()) {
    EXPECT_LT(std::min((i.position - a).norm(), (i.position - b).norm()), 0.005);
    EXPECT_NEAR(i.radius, 0.05, 0.002);
  }
}

TEST(FruitInstanceMap, TwoTracksOfPiecesOfOneHiddenAppleEndAsOne) {
  // Only pieces of a 4 cm apple ever show (radius estimates 1.2-1.5 cm), first on its left, later
  // on its right, 4.4 cm apart: their own radii would allow two apples there, but no apple is
  // smaller than 3 cm, so two instances 4.4 cm apart are one apple.
  std::mt19937 rng(17);
  FruitInstanceMap map;
  const Eigen::Vector3d a(1.8, 0.0, 1.0);
  auto piece = [&](const Eigen::Vector3d& offset, double radius, int f) {
    FruitObservation o = observe(a + offset, 0.003, rng, f * kFrame, radius);
    o.covariance = Eigen::Matrix3d::Identity() * 0.004 * 0.004;  // claims less than it is off
    o.radius_sigma = 0.015;
    return o;
  };
  int f = 0;
  for (; f < 20; ++f) map.update({piece({0, -0.022, 0}, 0.012, f)}, f * kFrame);
  for (; f < 40; ++f) map.update({piece({0, 0.022, 0}, 0.015, f)}, f * kFrame);
  EXPECT_EQ(map.confirmed().size(), 1u);
}

TEST(FruitInstanceMap, OutlierBeyondTheGateStartsAnInstanceThatIsPrunedUnconfirmed) {
  std::mt19937 rng(5);
  FruitInstanceMap map;
  const Eigen::Vector3d a(1.8, 0.0, 1.0);
  for (int f = 0; f < 10; ++f) map.update({observe(a, 0.005, rng, f * kFrame)}, f * kFrame);
  // A one-off false detection 30 cm away (e.g. a red poster seen through the trellis).
  FruitObservation ghost = observe(a + Eigen::Vector3d(0, 0.3, 0), 0.005, rng, 10 * kFrame);
  const auto ids = map.update({observe(a, 0.005, rng, 10 * kFrame), ghost}, 10 * kFrame);
  EXPECT_NE(ids[0], ids[1]);
  EXPECT_EQ(map.all().size(), 2u);
  EXPECT_EQ(map.confirmed().size(), 1u);
  // Keep seeing the real apple for longer than the confirmation window: the ghost goes.
  for (int f = 11; f < 11 + 40; ++f) map.update({observe(a, 0.005, rng, f * kFrame)}, f * kFrame);
  ASSERT_EQ(map.all().size(), 1u);
  EXPECT_EQ(map.all()[0].id, ids[0]);
}

TEST(FruitInstanceMap, FarBiasedFirstSightingIsMergedNotDuplicated) {
  // An apple first seen with a 6 cm depth bias (flying pixels), then correctly: the two tracks
  // must end as one instance.
  FruitInstanceMap map;
  const Eigen::Vector3d a(1.8, 0.0, 1.0);
  std::mt19937 rng(11);
  for (int f = 0; f < 5; ++f) {
    FruitObservation o = observe(a + Eigen::Vector3d(0.06, 0, 0), 0.002, rng, f * kFrame, 0.05);
    o.covariance = Eigen::Matrix3d::Identity() * 1e-6;  // wrongly confident
    map.update({o}, f * kFrame);
  }
  for (int f = 5; f < 20; ++f) map.update({observe(a, 0.003, rng, f * kFrame, 0.05)}, f * kFrame);
  EXPECT_EQ(map.confirmed().size(), 1u);
}

TEST(FruitInstanceMap, RejectsObservationsWithABrokenCovariance) {
  FruitInstanceMap map;
  FruitObservation bad;
  bad.position = Eigen::Vector3d(1, 0, 1);
  bad.covariance = -Eigen::Matrix3d::Identity();
  FruitObservation nan = bad;
  nan.covariance = Eigen::Matrix3d::Identity();
  nan.position.x() = std::nan("");
  const auto ids = map.update({bad, nan}, 0);
  EXPECT_EQ(ids, (std::vector<int>{-1, -1}));
  EXPECT_TRUE(map.all().empty());
}

TEST(FruitInstanceMap, GraspedApplesAreNotDraggedBySightingsOfTheHeldFruit) {
  FruitInstanceMap map;
  std::mt19937 rng(2);
  const Eigen::Vector3d a(1.8, 0.0, 1.0);
  for (int f = 0; f < 5; ++f) map.update({observe(a, 0.005, rng, f * kFrame)}, f * kFrame);
  const int id = map.confirmed().at(0).id;
  EXPECT_TRUE(map.markState(id, FruitState::kGrasped));
  EXPECT_FALSE(map.markState(id + 100, FruitState::kGrasped));
  map.update({observe(a + Eigen::Vector3d(-0.02, 0, 0), 0.005, rng, 6 * kFrame)}, 6 * kFrame);
  EXPECT_LT((map.find(id)->position - a).norm(), 0.01);
  EXPECT_EQ(map.find(id)->observations, 5);
}

TEST(FruitMapIo, TextRoundTripIsExactAndJsonNamesEveryField) {
  std::mt19937 rng(9);
  FruitInstanceMap map;
  for (int f = 0; f < 8; ++f) {
    map.update({observe({1.8, 0.1, 1.0}, 0.01, rng, f * kFrame), observe({1.8, -0.3, 1.2}, 0.01, rng, f * kFrame)},
               f * kFrame);
  }
  map.markState(map.all()[1].id, FruitState::kFailed);
  std::stringstream ss;
  writeFruitMapText(map.all(), ss);
  const auto back = readFruitMapText(ss, "mem");
  ASSERT_EQ(back.size(), map.all().size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    const FruitInstance &a = map.all()[k], &b = back[k];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.confirmed, b.confirmed);
    EXPECT_EQ(a.observations, b.observations);
    EXPECT_EQ(a.first_seen, b.first_seen);
    EXPECT_EQ(a.last_seen, b.last_seen);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.covariance, b.covariance);
  }
  std::stringstream js;
  writeFruitMapJson(map.all(), js);
  for (const char* key : {"\"id\"", "\"state\": \"failed\"", "\"covariance\"", "\"radius\"", "\"first_seen_ns\""}) {
    EXPECT_NE(js.str().find(key), std::string::npos) << key;
  }
}

TEST(FruitMapIo, MalformedFilesAreReportedWithTheLine) {
  std::stringstream wrong_header("hello\n");
  EXPECT_THROW(readFruitMapText(wrong_header, "m.fruit"), FruitMapFormatError);
  std::stringstream short_line("# dronebee fruit map v1\n1 seen 1 3 0 0 0.04 1 2\n");
  try {
    readFruitMapText(short_line, "m.fruit");
    FAIL() << "no error";
  } catch (const FruitMapFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("m.fruit:2:"), std::string::npos) << e.what();
  }
  std::stringstream bad_state("# dronebee fruit map v1\n1 eaten 1 3 0 0 0.04 1 2 3 1 0 0 1 0 1\n");
  EXPECT_THROW(readFruitMapText(bad_state, "m.fruit"), FruitMapFormatError);
  EXPECT_THROW(loadFruitMap("/nonexistent/dir/x.fruit"), FruitMapFormatError);
}

TEST(FruitMapService, SaveAndLoadKeepInstancesOccupancyAndIdsMoveOn) {
  FruitMapService svc;
  std::mt19937 rng(4);
  for (int f = 0; f < 5; ++f) svc.update({observe({1.8, 0.0, 1.0}, 0.01, rng, f * kFrame)}, f * kFrame);
  svc.markState(svc.instances().at(0).id, FruitState::kDelivered);
  std::vector<Eigen::Vector3d> wall;  // a trellis-like wall behind the apple
  for (double y = -0.5; y <= 0.5; y += 0.01) {
    for (double z = 0.5; z <= 1.5; z += 0.01) wall.emplace_back(2.0, y, z);
  }
  const std::string base = ::testing::TempDir() + "/fruit_map_roundtrip";
  svc.save(base);
  FruitMapService loaded;
  loaded.load(base);
  ASSERT_EQ(loaded.instances(true).size(), svc.instances(true).size());
  EXPECT_EQ(loaded.instances().at(0).state, FruitState::kDelivered);
  EXPECT_TRUE(loaded.occupancy().empty());
  // New apples get fresh ids after a load.
  const auto ids = loaded.update({observe({1.8, 0.5, 1.0}, 0.01, rng, 10 * kFrame)}, 10 * kFrame);
  EXPECT_GT(ids[0], svc.instances(true).back().id);

  // The occupancy travels as an OctoMap beside the instances.
  RigOccupancy occ;
  occ.insertPoints(wall, Eigen::Vector3d(0.5, 0.0, 1.0));
  const std::string base2 = base + "_occ";
  occ.save(base2 + ".bt");
  saveFruitMap({}, base2 + ".fruit");
  FruitMapService with_occ;
  with_occ.load(base2);
  EXPECT_EQ(with_occ.occupancy().occupiedLeafCount(), occ.occupiedLeafCount());
  EXPECT_TRUE(with_occ.occupancy().isOccupied({2.0, 0.0, 1.0}));
  for (const std::string& f : {base + ".fruit", base2 + ".fruit", base2 + ".bt"}) std::remove(f.c_str());
}

}  // namespace
}  // namespace dronebee::estimation
