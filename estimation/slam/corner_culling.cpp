#include "estimation/slam/corner_culling.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::estimation::slam {

int tileSizeAt(int tile_size, double level_scale) {
  return std::max(2, static_cast<int>(std::lround(tile_size / level_scale)));
}

void cullToTiles(const std::vector<Corner>& corners, int width, int height, int tile, std::vector<int>& best,
                 std::vector<Corner>& out) {
  out.clear();
  const int cols = (width + tile - 1) / tile, rows = (height + tile - 1) / tile;
  best.assign(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), -1);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Corner& c = corners[i];
    int& b = best[static_cast<std::size_t>((c.y / tile) * cols + c.x / tile)];
    if (b < 0 || c.score > corners[static_cast<std::size_t>(b)].score) b = static_cast<int>(i);
  }
  for (int b : best)
    if (b >= 0) out.push_back(corners[static_cast<std::size_t>(b)]);
}

void aggregateLevels(const std::vector<std::vector<Corner>>& per_level, const ImagePyramid& pyramid, int tile_size,
                     std::vector<int>& best, std::vector<LevelCorner>& out) {
  out.clear();
  const int width = pyramid.width(0), height = pyramid.height(0);
  const int cols = (width + tile_size - 1) / tile_size, rows = (height + tile_size - 1) / tile_size;
  best.assign(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), -1);
  for (std::size_t l = 0; l < per_level.size(); ++l) {
    const int level = static_cast<int>(l);
    for (const Corner& c : per_level[l]) {
      const int x0 = std::clamp(static_cast<int>(std::lround(pyramid.toLevel0X(level, c.x))), 0, width - 1);
      const int y0 = std::clamp(static_cast<int>(std::lround(pyramid.toLevel0Y(level, c.y))), 0, height - 1);
      const int tile = (y0 / tile_size) * cols + x0 / tile_size;
      int& b = best[static_cast<std::size_t>(tile)];
      if (b >= 0 && out[static_cast<std::size_t>(b)].corner.score >= c.score) continue;
      if (b >= 0) {
        out[static_cast<std::size_t>(b)] = LevelCorner{c, level, tile};
      } else {
        b = static_cast<int>(out.size());
        out.push_back(LevelCorner{c, level, tile});
      }
    }
  }
  // Tile order, so the result does not depend on which level filled a tile first.
  std::sort(out.begin(), out.end(), [](const LevelCorner& a, const LevelCorner& b) { return a.tile0 < b.tile0; });
}

}  // namespace dronebee::estimation::slam
