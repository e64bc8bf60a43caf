// Bounded-arc FAST: the fast path (SIMD compass test) finds exactly the pixels the full rule
// accepts; with the upper bound at 16 it is plain FAST (OpenCV's, without non-max suppression);
// the upper bound rejects blobs and keeps the corners of a square.
#include <set>
#include <utility>

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

#include "estimation/slam/bounded_fast.hpp"
#include "slam_test_images.hpp"

namespace dronebee::estimation::slam {
namespace {

using testing::blocksImage;
using testing::GreyImage;

std::set<std::pair<int, int>> cornerSet(const std::vector<Corner>& corners) {
  std::set<std::pair<int, int>> s;
  for (const Corner& c : corners) s.insert({c.x, c.y});
  return s;
}

TEST(SlamBoundedFast, CompassTestRejectsNoPixelTheFullRuleAccepts) {
  // 203 columns: the SIMD blocks of 16 and the scalar tail both run.
  const GreyImage im = blocksImage(203, 97, 7, 400);
  for (const auto& [arc_min, arc_max] : {std::pair{9, 14}, {3, 16}, {5, 10}, {12, 16}, {13, 15}, {16, 16}}) {
    const BoundedFast fast(FastParams{15, arc_min, arc_max});
    std::vector<Corner> found;
    const int border = 4;
    fast.detect(im.view(), border, found);
    std::set<std::pair<int, int>> expected;
    for (int y = border; y < im.height - border; ++y)
      for (int x = border; x < im.width - border; ++x)
        if (fast.isCorner(im.view(), x, y)) expected.insert({x, y});
    EXPECT_EQ(cornerSet(found), expected) << "arcs [" << arc_min << ", " << arc_max << "]";
    EXPECT_FALSE(expected.empty());
    for (const Corner& c : found) EXPECT_GT(c.score, 0);
  }
}

TEST(SlamBoundedFast, WithTheUpperBoundAt16ItIsPlainFast) {
  const GreyImage im = blocksImage(160, 120, 3, 200);
  const BoundedFast fast(FastParams{20, 9, 16});
  std::vector<Corner> ours;
  fast.detect(im.view(), 3, ours);
  const cv::Mat mat(im.height, im.width, CV_8UC1, const_cast<std::uint8_t*>(im.data.data()));
  std::vector<cv::KeyPoint> cv_points;
  cv::FAST(mat, cv_points, 20, false, cv::FastFeatureDetector::TYPE_9_16);
  std::set<std::pair<int, int>> theirs;
  for (const cv::KeyPoint& k : cv_points) theirs.insert({static_cast<int>(k.pt.x), static_cast<int>(k.pt.y)});
  EXPECT_EQ(cornerSet(ours), theirs);
  EXPECT_GT(theirs.size(), 100u);
}

TEST(SlamBoundedFast, UpperBoundRejectsBlobsButKeepsTheCornersOfASquare) {
  GreyImage im(64, 64, 50);
  for (int y = 20; y < 44; ++y)
    for (int x = 20; x < 44; ++x) im.at(x, y) = 200;  // a bright square: four corners, four edges
  im.at(8, 8) = 200;                                  // a one-pixel blob: all 16 circle pixels darker
  for (int y = 50; y < 53; ++y)
    for (int x = 8; x < 11; ++x) im.at(x, y) = 200;  // a 3x3 blob
  const BoundedFast bounded(FastParams{20, 9, 14}), plain(FastParams{20, 9, 16});
  EXPECT_TRUE(plain.isCorner(im.view(), 8, 8));
  EXPECT_FALSE(bounded.isCorner(im.view(), 8, 8));
  EXPECT_TRUE(plain.isCorner(im.view(), 9, 51));
  EXPECT_FALSE(bounded.isCorner(im.view(), 9, 51));
  std::vector<Corner> found;
  bounded.detect(im.view(), 3, found);
  // Only near the square's four corners; nothing on its straight edges or at the blobs.
  int near_corner = 0;
  for (const Corner& c : found) {
    const bool near_x = std::abs(c.x - 20) <= 3 || std::abs(c.x - 43) <= 3;
    const bool near_y = std::abs(c.y - 20) <= 3 || std::abs(c.y - 43) <= 3;
    EXPECT_TRUE(near_x && near_y) << "corner at " << c.x << ", " << c.y;
    near_corner += near_x && near_y;
  }
  EXPECT_GE(near_corner, 4);
  EXPECT_EQ(bounded.compassRun(), 2);
}

TEST(SlamBoundedFast, RejectsABadThresholdAndBorder) {
  EXPECT_THROW(BoundedFast(FastParams{0, 9, 14}), std::invalid_argument);
  EXPECT_THROW(BoundedFast(FastParams{20, 10, 9}), std::invalid_argument);
  const BoundedFast fast(FastParams{});
  std::vector<Corner> out;
  const GreyImage im(32, 32);
  EXPECT_THROW(fast.detect(im.view(), 2, out), std::invalid_argument);
}

}  // namespace
}  // namespace dronebee::estimation::slam
