#pragma once
// Procedural, seeded textures for the renderer: floor mat, wall posters, wood grain, aluminium,
// leaf and apple skin detail. Built once per world; rich in corners and blobs so that stereo SLAM
// has features to track.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace dronebee::sim {

/// Square RGB texture (size a power of two), linear 0..1 floats, sampled with wrap-around
/// (nearest texel; the wrap is a bit mask).
struct Texture {
  int size = 0;
  std::vector<Eigen::Vector3f> texels;
  // Set by setSize(): the sampling constants.
  int shift = 0;      // log2(size)
  double scale = 0;   // size
  double offset = 0;  // 2^20 size: keeps the truncation a floor for |u|, |v| < 2^20 repeats
  void setSize(int n) {
    size = n;
    shift = 0;
    while ((1 << shift) < n) ++shift;
    scale = n;
    offset = 1048576.0 * n;
  }
  const Eigen::Vector3f& at(double u, double v) const {
    const int mask = size - 1;
    const int x = static_cast<int>(u * scale + offset) & mask;
    const int y = static_cast<int>(v * scale + offset) & mask;
    return texels[static_cast<std::size_t>((y << shift) + x)];
  }
};

enum class TextureId { kFloor, kWall, kCeiling, kWood, kAluminium, kLeaf, kStem, kPlain, kCount };

/// Fractal value noise in [0, 1], periodic with period `period` cells (seeded).
double valueNoise(double x, double y, int period, std::uint64_t seed);

std::vector<Texture> makeTextures(std::uint64_t seed);

}  // namespace dronebee::sim
