#pragma once
// Procedural, seeded textures for the renderer: floor mat, wall posters, wood grain, aluminium,
// leaf and apple skin detail. Built once per world; rich in corners and blobs so that stereo SLAM
// has features to track.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace dronebee::sim {

/// Square RGB texture, linear 0..1 floats, sampled with wrap-around (nearest texel).
struct Texture {
  int size = 0;
  std::vector<Eigen::Vector3f> texels;
  const Eigen::Vector3f& at(double u, double v) const {
    const int n = size;
    int x = static_cast<int>(u * n) % n;
    int y = static_cast<int>(v * n) % n;
    if (x < 0) x += n;
    if (y < 0) y += n;
    return texels[static_cast<std::size_t>(y * n + x)];
  }
};

enum class TextureId { kFloor, kWall, kCeiling, kWood, kAluminium, kLeaf, kStem, kCount };

/// Fractal value noise in [0, 1], periodic with period `period` cells (seeded).
double valueNoise(double x, double y, int period, std::uint64_t seed);

std::vector<Texture> makeTextures(std::uint64_t seed);

}  // namespace dronebee::sim
