#include "sim/depth_model.hpp"

#include <cmath>
#include <limits>

namespace dronebee::sim {

namespace {

/// Largest jump from z to a 4-neighbour (left, right, up, down; ties go to the first) and the far
/// side of it. A neighbour that saw nothing (+inf) is an infinite jump whose far side is z
/// itself; a missing neighbour (outside the image) is NaN and is skipped.
inline void largestJump(double z, const double zn[4], double& jump, double& other) {
  jump = 0;
  other = z;
  for (int k = 0; k < 4; ++k) {
    const double d = std::abs(zn[k] - z);  // NaN for a missing neighbour: never > jump
    if (d > jump) {
      jump = d;
      other = zn[k];
    }
  }
  if (!(other < std::numeric_limits<double>::infinity())) other = z;
}

}  // namespace

std::vector<float> applyDepthNoise(const std::vector<float>& truth, int width, int height,
                                   const description::DepthNoiseParams& p, PixelNoise& rng) {
  std::vector<float> out(truth.size(), 0.0f);
  const float* t = truth.data();
  float* o = out.data();
  const double none = std::numeric_limits<double>::quiet_NaN();
  const std::size_t w = static_cast<std::size_t>(width);
  const double min_depth = p.min_depth, max_depth = p.max_depth, threshold = p.edge_threshold;
  const double invalid = p.edge_invalid_prob, flying = p.edge_invalid_prob + p.edge_flying_prob;
  const double dropout = p.dropout_prob, coeff = p.coeff;
  for (int y = 0; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * w;
    const bool top = y == 0, bottom = y + 1 == height;
    for (int x = 0; x < width; ++x) {
      const std::size_t i = row + static_cast<std::size_t>(x);
      const double z = t[i];
      if (!(z >= min_depth && z <= max_depth)) continue;  // also +inf / NaN: nothing hit
      const double zn[4] = {x > 0 ? t[i - 1] : none, x + 1 < width ? t[i + 1] : none, top ? none : t[i - w],
                            bottom ? none : t[i + w]};
      double jump, other;
      largestJump(z, zn, jump, other);
      double value = z;
      if (jump > threshold) {
        const double r = rng.uniform();
        if (r < invalid) continue;
        if (r < flying) value = z + rng.uniform() * (other - z);
      } else if (dropout > 0 && rng.uniform() < dropout) {
        continue;
      }
      o[i] = static_cast<float>(value + coeff * value * value * rng.gaussian());
    }
  }
  return out;
}

}  // namespace dronebee::sim
