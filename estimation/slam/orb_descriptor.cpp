#include "estimation/slam/orb_descriptor.hpp"

#include <cmath>
#include <random>

namespace dronebee::estimation::slam {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Standard normal samples from mt19937 (whose output the standard fixes) by Box-Muller, because
/// std::normal_distribution may differ between standard libraries.
class Gaussian {
 public:
  explicit Gaussian(std::uint32_t seed) : rng_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(rng_()) + 0.5) / 4294967296.0;
    const double u2 = (static_cast<double>(rng_()) + 0.5) / 4294967296.0;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937 rng_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace

OrbDescriptor::OrbDescriptor(std::uint32_t seed) {
  for (int dy = 0; dy <= kPatchRadius; ++dy)
    half_width_[static_cast<std::size_t>(dy)] =
        static_cast<int>(std::floor(std::sqrt(kPatchRadius * kPatchRadius - dy * dy + 0.5)));
  Gaussian g(seed);
  const double sigma = 31.0 / 5.0;
  const int r2 = kPatternRadius * kPatternRadius;
  auto point = [&](int& x, int& y) {
    do {
      x = static_cast<int>(std::lround(sigma * g()));
      y = static_cast<int>(std::lround(sigma * g()));
    } while (x * x + y * y > r2);
  };
  for (std::size_t i = 0; i < 256; ++i) {
    int ax, ay, bx, by;
    do {
      point(ax, ay);
      point(bx, by);
    } while (ax == bx && ay == by);  // a test of a pixel against itself says nothing
    pattern_[4 * i] = static_cast<std::int8_t>(ax);
    pattern_[4 * i + 1] = static_cast<std::int8_t>(ay);
    pattern_[4 * i + 2] = static_cast<std::int8_t>(bx);
    pattern_[4 * i + 3] = static_cast<std::int8_t>(by);
  }
  rotated_.resize(static_cast<std::size_t>(kAngleSteps) * pattern_.size());
  for (int k = 0; k < kAngleSteps; ++k) {
    const double a = 2.0 * kPi * k / kAngleSteps, c = std::cos(a), s = std::sin(a);
    std::int8_t* out = rotated_.data() + static_cast<std::size_t>(k) * pattern_.size();
    for (std::size_t j = 0; j < pattern_.size(); j += 2) {
      const double x = pattern_[j], y = pattern_[j + 1];
      // Rounding may push a point of radius 13 to 13.5 at most: still inside the disc of 15.
      out[j] = static_cast<std::int8_t>(std::lround(c * x - s * y));
      out[j + 1] = static_cast<std::int8_t>(std::lround(s * x + c * y));
    }
  }
}

float OrbDescriptor::orientation(const ImageView& level, int x, int y) const {
  const std::uint8_t* centre = level.row(y) + x;
  int m10 = 0, m01 = 0;
  for (int u = -kPatchRadius; u <= kPatchRadius; ++u) m10 += u * centre[u];
  // Rows above and below the centre in pairs: their x moments add, their y moments subtract.
  for (int v = 1; v <= kPatchRadius; ++v) {
    const std::uint8_t* below = centre + v * level.stride;
    const std::uint8_t* above = centre - v * level.stride;
    const int w = half_width_[static_cast<std::size_t>(v)];
    int sum_v = 0;
    for (int u = -w; u <= w; ++u) {
      const int b = below[u], a = above[u];
      sum_v += b - a;
      m10 += u * (b + a);
    }
    m01 += v * sum_v;
  }
  return static_cast<float>(std::atan2(static_cast<double>(m01), static_cast<double>(m10)));
}

void OrbDescriptor::describe(const ImageView& blurred, int x, int y, float angle, Descriptor& out) const {
  double turns = angle / (2.0 * kPi);
  turns -= std::floor(turns);
  const int step = static_cast<int>(std::lround(turns * kAngleSteps)) % kAngleSteps;
  const std::int8_t* p = rotated_.data() + static_cast<std::size_t>(step) * pattern_.size();
  const std::uint8_t* centre = blurred.row(y) + x;
  const std::ptrdiff_t stride = blurred.stride;
  for (std::size_t w = 0; w < 4; ++w) {
    std::uint64_t bits = 0;
    for (unsigned b = 0; b < 64; ++b, p += 4) {
      const int ia = centre[p[1] * stride + p[0]], ib = centre[p[3] * stride + p[2]];
      bits |= static_cast<std::uint64_t>(ia < ib) << b;
    }
    out.bits[w] = bits;
  }
}

}  // namespace dronebee::estimation::slam
