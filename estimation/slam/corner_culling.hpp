#pragma once
// Pyramidal culling and aggregation of corners. Each level is cut into square tiles and only the
// strongest corner of a tile survives, which spreads the features over the image and stands in for
// non-maximum suppression. The tiles of level l are tile_size / scale^l of its pixels, so every
// level's tiles cover about the same part of the scene. A corner that survives on several levels
// is then the same scene corner seen at several scales: aggregation keeps, for each tile of the
// level-0 grid, the one surviving corner with the highest score over all levels.
#include <vector>

#include "estimation/slam/bounded_fast.hpp"
#include "estimation/slam/image_pyramid.hpp"

namespace dronebee::estimation::slam {

/// A corner with its level, and the level-0 tile it falls in.
struct LevelCorner {
  Corner corner;  // level pixels
  int level = 0;
  int tile0 = 0;  // index in the level-0 tile grid (row-major)
};

/// Tile side (level pixels) on level `level`: round(tile_size / scale^level), at least 2.
int tileSizeAt(int tile_size, double level_scale);

/// Replaces `out` with the strongest corner of each `tile` x `tile` tile of a width x height image
/// (a tie goes to the first in `corners`' order), in tile order. `best` is scratch, reused.
void cullToTiles(const std::vector<Corner>& corners, int width, int height, int tile, std::vector<int>& best,
                 std::vector<Corner>& out);

/// Replaces `out` with the strongest of the `per_level` survivors in each tile of the level-0
/// grid of `tile_size` pixels (a tie goes to the finer level), in level-0 tile order. `best` is
/// scratch, reused.
void aggregateLevels(const std::vector<std::vector<Corner>>& per_level, const ImagePyramid& pyramid, int tile_size,
                     std::vector<int>& best, std::vector<LevelCorner>& out);

}  // namespace dronebee::estimation::slam
