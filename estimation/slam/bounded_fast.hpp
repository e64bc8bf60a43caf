#pragma once
// FAST corners with bounded rectification (see fast_arc_table.hpp) on one image or pyramid level.
// Per pixel: a cheap test on the four compass pixels of the circle (0, 4, 8, 12) rejects most
// pixels; the survivors get their bright and dark arc masks and one table lookup each.
//
// The compass test must never reject a pixel the table accepts: any run of n consecutive circle
// pixels contains at least floor(n / 4) consecutive compass pixels, so a pixel needs that many
// adjacent bright (or dark) compass pixels to have an arc of length >= arc_min. For arc_min = 9 that
// is two adjacent compass pixels; for arc_min < 4 there is no test. arc_max cannot be tested on
// the compass pixels (four of them say nothing about where a run ends).
#include <cstdint>
#include <vector>

#include "estimation/slam/fast_arc_table.hpp"
#include "estimation/slam/image_view.hpp"
#include "estimation/slam/slam_params.hpp"

namespace dronebee::estimation::slam {

/// A corner on one level, in that level's pixels.
struct Corner {
  int x = 0, y = 0;
  int score = 0;  // sum over the accepted arc's mask of (|pixel - centre| - threshold)
};

struct ArcMasks {
  std::uint16_t bright = 0, dark = 0;
};

class BoundedFast {
 public:
  /// Throws std::invalid_argument for a threshold outside [1, 254] or bad arc bounds.
  explicit BoundedFast(const FastParams& params);

  /// Replaces `out` with the corners of `image` that are at least `border` (>= 3) pixels from
  /// every edge, in row-major order. `out` keeps its capacity (no allocation once it has grown).
  void detect(const ImageView& image, int border, std::vector<Corner>& out) const;

  /// The arc masks at (x, y), at least 3 pixels inside the image (for tests and tools).
  ArcMasks masksAt(const ImageView& image, int x, int y) const;
  /// Whether (x, y) is a corner by the full rule, without the compass test (tests compare).
  bool isCorner(const ImageView& image, int x, int y) const;
  /// How many adjacent compass pixels the early test asks for (floor(arc_min / 4)).
  int compassRun() const { return compass_run_; }

 private:
  /// The score of (x, y) if it is a corner, else 0 (corners score >= 1: every pixel of an
  /// accepted arc differs from the centre by more than the threshold).
  int scoreAt(const std::uint8_t* p, std::ptrdiff_t stride) const;
  FastArcTable table_;
  int threshold_;
  int compass_run_;
};

}  // namespace dronebee::estimation::slam
