#pragma once
// Seeded random numbers for the simulator. Every random process draws from its own stream, derived
// from the caller's seed and the stream's name, so that switching one sensor off does not change
// the noise another one sees.
#include <cstdint>
#include <random>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace dronebee::sim {

/// splitmix64 finaliser: decorrelates nearby seeds.
constexpr std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

constexpr std::uint64_t streamSeed(std::uint64_t seed, std::string_view stream) {
  std::uint64_t h = 0xCBF29CE484222325ull;  // FNV-1a of the stream name
  for (char c : stream) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001B3ull;
  return mixSeed(seed ^ h);
}

class Rng {
 public:
  Rng(std::uint64_t seed, std::string_view stream) : engine_(streamSeed(seed, stream)) {}
  double gaussian() { return normal_(engine_); }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(engine_);
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  Eigen::Vector3d gaussian3() { return Eigen::Vector3d(gaussian(), gaussian(), gaussian()); }
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_;
};

/// Cheap per-pixel noise for the image sensors: a xorshift64* stream indexing a table of 64 Ki
/// seeded standard normals (exact N(0,1) marginals; successive draws are independent while the
/// stream does not revisit a state, i.e. for 2^64 draws). Also uniform draws. Deterministic.
class PixelNoise {
 public:
  PixelNoise(std::uint64_t seed, std::string_view stream) : state_(streamSeed(seed, stream) | 1ull) {
    Rng rng(seed, stream);
    table_.resize(1u << 16);
    for (float& v : table_) v = static_cast<float>(rng.gaussian());
  }
  std::uint64_t bits() {
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    return state_ * 0x2545F4914F6CDD1Dull;
  }
  float gaussian() { return table_[bits() >> 48]; }
  /// out[i] = scale * N(0,1), i = 0..n-1, for whole images: each 64-bit output feeds four
  /// table indices (its four 16-bit lanes), so a frame costs a quarter of the generator steps of n
  /// gaussian() calls. Marginals stay exact; the lanes of one output come from one multiply and
  /// are only very weakly dependent, which pixel noise does not show. Deterministic.
  void gaussians(float* out, std::size_t n, float scale) {
    std::uint64_t s = state_;
    const float* table = table_.data();
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
      s ^= s >> 12;
      s ^= s << 25;
      s ^= s >> 27;
      const std::uint64_t r = s * 0x2545F4914F6CDD1Dull;
      out[i] = scale * table[r >> 48];
      out[i + 1] = scale * table[(r >> 32) & 0xFFFFu];
      out[i + 2] = scale * table[(r >> 16) & 0xFFFFu];
      out[i + 3] = scale * table[r & 0xFFFFu];
    }
    for (; i < n; ++i) {
      s ^= s >> 12;
      s ^= s << 25;
      s ^= s >> 27;
      out[i] = scale * table[(s * 0x2545F4914F6CDD1Dull) >> 48];
    }
    state_ = s;
  }
  double uniform() { return static_cast<double>(bits() >> 11) * (1.0 / 9007199254740992.0); }

 private:
  std::uint64_t state_;
  std::vector<float> table_;
};

}  // namespace dronebee::sim
