#pragma once
// Seeded random numbers for the simulator. Every random process draws from its own stream, derived
// from the caller's seed and the stream's name, so that switching one sensor off does not change
// the noise another one sees.
#include <cstdint>
#include <random>
#include <string_view>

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

}  // namespace dronebee::sim
