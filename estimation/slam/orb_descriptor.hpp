#pragma once
// Orientation and descriptor of a corner, as ORB defines them (Rublee et al., ICCV 2011) but with a
// sampling pattern of our own: the orientation is the direction from the corner to the intensity
// centroid of the disc of radius 15 around it; the descriptor is 256 binary tests
// I(a_i) < I(b_i) on the blurred level, the point pairs (a_i, b_i) rotated by that orientation.
//
// The pattern: 256 pairs of points drawn once from an isotropic Gaussian (sigma = 31 / 5 px, the
// "G II" sampling of the BRIEF paper), kept inside radius 13 so that any rotation stays inside the
// disc, from a fixed seed (same bits on every platform: mt19937 and our own Box-Muller). It is
// rotated ahead of time into 30 steps of 12 degrees; a descriptor uses the step nearest its angle.
#include <array>
#include <cstdint>
#include <vector>

#include "estimation/slam/features.hpp"
#include "estimation/slam/image_view.hpp"

namespace dronebee::estimation::slam {

class OrbDescriptor {
 public:
  static constexpr int kPatchRadius = 15;    // orientation disc
  static constexpr int kPatternRadius = 13;  // every test point, at any rotation
  /// Pixels a corner must keep from the level's edges for both.
  static constexpr int kBorder = kPatchRadius + 1;
  static constexpr int kAngleSteps = 30;
  static constexpr std::uint32_t kDefaultSeed = 0x5eedb0b5u;

  explicit OrbDescriptor(std::uint32_t seed = kDefaultSeed);

  /// Intensity-centroid angle (rad, atan2(m01, m10) with y down) at level pixel (x, y), at least
  /// kBorder from the edges.
  float orientation(const ImageView& level, int x, int y) const;
  /// The 256-bit descriptor at (x, y) on the blurred level for `angle`.
  void describe(const ImageView& blurred, int x, int y, float angle, Descriptor& out) const;

  /// The unrotated pattern: pair i is points (x, y) a = [4i, 4i+1], b = [4i+2, 4i+3].
  const std::array<std::int8_t, 1024>& pattern() const { return pattern_; }

 private:
  std::array<int, kPatchRadius + 1> half_width_{};  // disc: |dx| <= half_width_[|dy|]
  std::array<std::int8_t, 1024> pattern_{};
  std::vector<std::int8_t> rotated_;  // kAngleSteps x 1024
};

}  // namespace dronebee::estimation::slam
