#include "sim/depth_model.hpp"

#include <cmath>

namespace dronebee::sim {

std::vector<float> applyDepthNoise(const std::vector<float>& truth, int width, int height,
                                   const DepthNoiseParams& p, PixelNoise& rng) {
  std::vector<float> out(truth.size(), 0.0f);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * width + x);
      const double z = truth[i];
      if (!std::isfinite(z) || z < p.min_depth || z > p.max_depth) continue;
      // Largest jump to a 4-neighbour, and the far side of it.
      double jump = 0, other = z;
      const int nx[4] = {x - 1, x + 1, x, x};
      const int ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= width || ny[k] >= height) continue;
        const double zn = truth[static_cast<std::size_t>(ny[k] * width + nx[k])];
        const double d = std::isfinite(zn) ? std::abs(zn - z) : 1e9;
        if (d > jump) {
          jump = d;
          other = std::isfinite(zn) ? zn : z;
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
      out[i] = static_cast<float>(value + depthSigma(p, value) * rng.gaussian());
    }
  }
  return out;
}

}  // namespace dronebee::sim
