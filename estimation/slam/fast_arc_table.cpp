#include "estimation/slam/fast_arc_table.hpp"

#include <stdexcept>

namespace dronebee::estimation::slam {

int longestCircularArc(std::uint16_t mask) {
  if (mask == 0xFFFFu) return 16;
  // Two copies side by side turn a run that wraps past bit 15 into a straight one; each step of
  // x &= x << 1 shortens every run by one, so the steps until nothing is left are the longest.
  std::uint32_t x = static_cast<std::uint32_t>(mask) | (static_cast<std::uint32_t>(mask) << 16);
  int n = 0;
  while (x != 0) {
    x &= x << 1;
    ++n;
  }
  return n;
}

FastArcTable::FastArcTable(int arc_min, int arc_max) : arc_min_(arc_min), arc_max_(arc_max) {
  if (arc_min < 1 || arc_max > 16 || arc_min > arc_max)
    throw std::invalid_argument("FAST arc bounds must satisfy 1 <= arc_min <= arc_max <= 16");
  for (std::uint32_t m = 0; m < 65536u; ++m) {
    const int n = longestCircularArc(static_cast<std::uint16_t>(m));
    if (n >= arc_min && n <= arc_max) bits_[m >> 6] |= std::uint64_t{1} << (m & 63u);
  }
}

}  // namespace dronebee::estimation::slam
