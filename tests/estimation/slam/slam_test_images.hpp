#pragma once
// Images the SLAM tests share: seeded noise with blocks (corners of every kind), and a rendered
// stereo pair of the simulator's room with its true depth.
#include <cstdint>
#include <random>
#include <vector>

#include "estimation/slam/image_view.hpp"

namespace dronebee::estimation::slam::testing {

/// An owned grey image with a view of itself.
struct GreyImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> data;
  GreyImage() = default;
  GreyImage(int w, int h, std::uint8_t fill = 0)
      : width(w), height(h), data(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}
  std::uint8_t& at(int x, int y) { return data[static_cast<std::size_t>(y * width + x)]; }
  ImageView view() const { return ImageView{data.data(), width, height, width}; }
};

/// Random rectangles of random grey over a noisy background: corners, edges and blobs.
inline GreyImage blocksImage(int width, int height, std::uint32_t seed, int blocks = 150) {
  std::mt19937 rng(seed);
  GreyImage im(width, height);
  for (std::uint8_t& p : im.data) p = static_cast<std::uint8_t>(100 + rng() % 40);
  for (int b = 0; b < blocks; ++b) {
    const int w = 1 + static_cast<int>(rng() % 30), h = 1 + static_cast<int>(rng() % 30);
    const int x0 = static_cast<int>(rng() % static_cast<unsigned>(width)),
              y0 = static_cast<int>(rng() % static_cast<unsigned>(height));
    const auto v = static_cast<std::uint8_t>(rng() % 256);
    for (int y = y0; y < std::min(height, y0 + h); ++y)
      for (int x = x0; x < std::min(width, x0 + w); ++x) im.at(x, y) = v;
  }
  return im;
}

}  // namespace dronebee::estimation::slam::testing
