// The bounded-rectification table against a brute-force walk round the circle, for every mask.
#include <gtest/gtest.h>

#include "estimation/slam/fast_arc_table.hpp"

namespace dronebee::estimation::slam {
namespace {

/// Longest circular run of set bits, by starting at every bit and walking clockwise.
int bruteForceArc(unsigned mask) {
  int longest = 0;
  for (int start = 0; start < 16; ++start) {
    int n = 0;
    while (n < 16 && (mask >> ((start + n) % 16) & 1u)) ++n;
    longest = std::max(longest, n);
  }
  return longest;
}

TEST(SlamFastArcTable, AgreesWithABruteForceArcCountForAll65536Masks) {
  const FastArcTable table(9, 14), plain(9, 16), narrow(12, 12);
  int accepted = 0;
  for (unsigned m = 0; m < 65536u; ++m) {
    const int n = bruteForceArc(m);
    const auto mask = static_cast<std::uint16_t>(m);
    ASSERT_EQ(longestCircularArc(mask), n) << "mask " << m;
    ASSERT_EQ(table.accepts(mask), n >= 9 && n <= 14) << "mask " << m;
    ASSERT_EQ(plain.accepts(mask), n >= 9) << "mask " << m;
    ASSERT_EQ(narrow.accepts(mask), n == 12) << "mask " << m;
    accepted += table.accepts(mask);
  }
  EXPECT_GT(accepted, 0);
}

TEST(SlamFastArcTable, RunsThatWrapPastBit15CountAsOneArc) {
  const FastArcTable table(9, 14);
  // Bits 12..15 and 0..4: one arc of 9 across the top of the circle.
  EXPECT_EQ(longestCircularArc(0xF01Fu), 9);
  EXPECT_TRUE(table.accepts(0xF01Fu));
  // A full circle (a blob's centre) and 15 of 16 (the end of a thin line) are too long.
  EXPECT_FALSE(table.accepts(0xFFFFu));
  EXPECT_FALSE(table.accepts(0x7FFFu));
  EXPECT_FALSE(table.accepts(0x00FFu));  // 8: too short
}

TEST(SlamFastArcTable, RejectsBoundsOutsideTheCircle) {
  EXPECT_THROW(FastArcTable(0, 14), std::invalid_argument);
  EXPECT_THROW(FastArcTable(9, 17), std::invalid_argument);
  EXPECT_THROW(FastArcTable(12, 9), std::invalid_argument);
}

}  // namespace
}  // namespace dronebee::estimation::slam
