#include "sim/depth_model.hpp"

#include <cmath>
#include <limits>

namespace dronebee::sim {

std::vector<float> applyDepthNoise(const std::vector<float>& truth, int width, int height,
                                   const DepthNoiseParams& p, PixelNoise& rng) {
  std::vector<float> out(truth.size(), 0.0f);
  const float* t = truth.data();
  float* o = out.data();
  const double kNoNeighbour = std::numeric_limits<double>::quiet_NaN();
  for (int y = 0; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y * width);
    for (int x = 0; x < width; ++x) {
      const std::size_t i = row + static_cast<std::size_t>(x);
      const double z = t[i];
      // Also rejects +inf and NaN (nothing hit).
      if (!(z >= p.min_depth && z <= p.max_depth)) continue;
      // Largest jump to a 4-neighbour (left, right, up, down: ties go to the first), and the
      // far side of it; a neighbour that saw nothing counts as a 1e9 m jump to our own depth.
      const double zn[4] = {x > 0 ? t[i - 1] : kNoNeighbour,
                            x + 1 < width ? t[i + 1] : kNoNeighbour,
                            y > 0 ? t[i - static_cast<std::size_t>(width)] : kNoNeighbour,
                            y + 1 < height ? t[i + static_cast<std::size_t>(width)] : kNoNeighbour};
      double jump = 0, other = z;
      for (int k = 0; k < 4; ++k) {
        if (std::isnan(zn[k])) continue;  // outside the image
        const bool finite = zn[k] < std::numeric_limits<double>::infinity();
        const double d = finite ? std::abs(zn[k] - z) : 1e9;
        if (d > jump) {
          jump = d;
          other = finite ? zn[k] : z;
        }
      }
      double value = z;
      if (jump > p.edge_threshold) {
        const double r = rng.uniform();
        if (r < p.edge_invalid_prob) continue;
        if (r < p.edge_invalid_prob + p.edge_flying_prob) value = z + rng.uniform() * (other - z);
      } else if (p.dropout_prob > 0 && rng.uniform() < p.dropout_prob) {
        continue;
      }
      o[i] = static_cast<float>(value + depthSigma(p, value) * rng.gaussian());
    }
  }
  return out;
}

}  // namespace dronebee::sim
