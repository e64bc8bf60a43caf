// Tile culling keeps one corner per tile, the strongest; aggregation keeps one level per level-0
// tile, the one with the highest score.
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "estimation/slam/corner_culling.hpp"

namespace dronebee::estimation::slam {
namespace {

TEST(SlamCornerCulling, KeepsExactlyTheStrongestCornerOfEachTile) {
  std::mt19937 rng(5);
  std::vector<Corner> corners;
  const int width = 100, height = 70, tile = 12;
  for (int i = 0; i < 600; ++i)
    corners.push_back(
        Corner{static_cast<int>(rng() % width), static_cast<int>(rng() % height), 1 + static_cast<int>(rng() % 500)});
  std::map<int, int> strongest;  // tile -> best score
  for (const Corner& c : corners) {
    const int t = (c.y / tile) * ((width + tile - 1) / tile) + c.x / tile;
    strongest[t] = std::max(strongest[t], c.score);
  }
  std::vector<int> scratch;
  std::vector<Corner> kept;
  cullToTiles(corners, width, height, tile, scratch, kept);
  ASSERT_EQ(kept.size(), strongest.size());  // one per occupied tile, no more, no fewer
  std::map<int, int> seen;
  for (const Corner& c : kept) {
    const int t = (c.y / tile) * ((width + tile - 1) / tile) + c.x / tile;
    EXPECT_EQ(++seen[t], 1) << "tile " << t << " kept twice";
    EXPECT_EQ(c.score, strongest[t]) << "tile " << t;
  }
}

TEST(SlamCornerCulling, TilesShrinkWithTheLevelScale) {
  EXPECT_EQ(tileSizeAt(12, 1.0), 12);
  EXPECT_EQ(tileSizeAt(12, 1.2), 10);
  EXPECT_EQ(tileSizeAt(12, 1.44), 8);
  EXPECT_EQ(tileSizeAt(12, 1.728), 7);
  EXPECT_EQ(tileSizeAt(3, 8.0), 2);
}

TEST(SlamCornerCulling, AggregationKeepsTheBestLevelAtEachLevel0Location) {
  const ImagePyramid pyramid(PyramidParams{4, 1.2}, 432, 240);
  std::vector<std::vector<Corner>> per_level(4);
  // One scene corner near level-0 (100, 60), found on three levels; the level-2 one scores best.
  auto at = [&](int level, double x0, double y0, int score) {
    per_level[static_cast<std::size_t>(level)].push_back(
        Corner{static_cast<int>(std::lround((x0 + 0.5) / pyramid.scaleX(level) - 0.5)),
               static_cast<int>(std::lround((y0 + 0.5) / pyramid.scaleY(level) - 0.5)), score});
  };
  at(0, 100, 60, 40);
  at(1, 100, 60, 55);
  at(2, 100, 60, 90);
  // Another corner in another tile, on level 0 only; and a tie on one tile between levels 0 and 3.
  at(0, 300, 200, 10);
  at(0, 200, 150, 30);
  at(3, 200, 150, 30);
  std::vector<int> scratch;
  std::vector<LevelCorner> out;
  aggregateLevels(per_level, pyramid, 12, scratch, out);
  ASSERT_EQ(out.size(), 3u);
  std::map<int, LevelCorner> by_tile;
  for (const LevelCorner& c : out) EXPECT_TRUE(by_tile.emplace(c.tile0, c).second) << "tile " << c.tile0;
  const int cols = (432 + 11) / 12;
  const LevelCorner& a = by_tile.at((60 / 12) * cols + 100 / 12);
  EXPECT_EQ(a.level, 2);
  EXPECT_EQ(a.corner.score, 90);
  EXPECT_EQ(by_tile.at((200 / 12) * cols + 300 / 12).level, 0);
  EXPECT_EQ(by_tile.at((150 / 12) * cols + 200 / 12).level, 0);  // a tie goes to the finer level
  for (std::size_t i = 1; i < out.size(); ++i) EXPECT_LT(out[i - 1].tile0, out[i].tile0);
}

}  // namespace
}  // namespace dronebee::estimation::slam
