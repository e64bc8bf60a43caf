#pragma once
// The bounded-rectification rule of the FAST detector as one table lookup. A 16-bit arc mask has
// bit i set when pixel i of the Bresenham circle of radius 3 (0 at the top, clockwise) is brighter
// than centre + threshold (or, in the other mask, darker than centre - threshold). The table says
// for each of the 65,536 masks whether its longest circular run of set bits is in
// [arc_min, arc_max]: plain FAST asks only for >= arc_min, and so also fires on straight edges
// and on small blobs, whose arcs run much longer (an isolated dark dot sets all 16 bits).
#include <array>
#include <cstdint>

namespace dronebee::estimation::slam {

/// The longest run of set bits in `mask` read as a circle of 16 bits (0..16).
int longestCircularArc(std::uint16_t mask);

class FastArcTable {
 public:
  /// Throws std::invalid_argument unless 1 <= arc_min <= arc_max <= 16.
  FastArcTable(int arc_min, int arc_max);

  bool accepts(std::uint16_t mask) const { return ((bits_[mask >> 6] >> (mask & 63u)) & 1u) != 0; }
  int arcMin() const { return arc_min_; }
  int arcMax() const { return arc_max_; }

 private:
  // One bit per mask: 8 KiB, so the whole table stays in the L1 cache while detecting.
  std::array<std::uint64_t, 1024> bits_{};
  int arc_min_, arc_max_;
};

}  // namespace dronebee::estimation::slam
