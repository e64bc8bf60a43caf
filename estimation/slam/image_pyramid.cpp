#include "estimation/slam/image_pyramid.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace dronebee::estimation::slam {
namespace {

// The smallest level still holds a descriptor patch and a FAST circle with room to spare.
constexpr int kMinLevelSide = 40;
// Gaussian sigma 2 sampled at 0..3 and scaled to sum to 256 (1 + 2 x the rest): the descriptor
// compares single pixels, and smoothing first makes those tests stable to noise (BRIEF's
// authors found sigma 2 over a 7x7 window best).
constexpr int kTaps[4] = {56, 48, 34, 18};

/// Bilinear taps of a resize from `from` to `to` samples (pixel centres aligned:
/// src + 0.5 = (dst + 0.5) from / to).
void taps(int from, int to, std::vector<int>& index, std::vector<int>& weight) {
  index.resize(static_cast<std::size_t>(to));
  weight.resize(static_cast<std::size_t>(to));
  const double r = static_cast<double>(from) / to;
  for (int i = 0; i < to; ++i) {
    const double s = std::clamp((i + 0.5) * r - 0.5, 0.0, from - 1.0);
    int i0 = std::min(static_cast<int>(s), from - 2);
    const int w = static_cast<int>(std::lround((s - i0) * 128.0));
    index[static_cast<std::size_t>(i)] = i0;
    weight[static_cast<std::size_t>(i)] = w;
  }
}

/// Reflect-101 index (abcd|cba) for |i| within one image side.
int reflect(int i, int n) {
  return i < 0 ? -i : (i >= n ? 2 * n - 2 - i : i);
}

}  // namespace

ImagePyramid::ImagePyramid(const PyramidParams& params, int width, int height) {
  if (params.levels < 1) throw std::invalid_argument("image pyramid: levels must be >= 1");
  if (!(params.scale > 1.0)) throw std::invalid_argument("image pyramid: scale must be > 1");
  levels_.resize(static_cast<std::size_t>(params.levels));
  double s = 1.0;
  for (int l = 0; l < params.levels; ++l, s *= params.scale) {
    Level& level = levels_[static_cast<std::size_t>(l)];
    level.width = static_cast<int>(std::lround(width / s));
    level.height = static_cast<int>(std::lround(height / s));
    if (level.width < kMinLevelSide || level.height < kMinLevelSide)
      throw std::invalid_argument("image pyramid: " + std::to_string(width) + "x" + std::to_string(height) +
                                  " is too small for " + std::to_string(params.levels) + " levels at scale " +
                                  std::to_string(params.scale));
    level.sx = static_cast<double>(width) / level.width;
    level.sy = static_cast<double>(height) / level.height;
    level.image.resize(static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height));
    level.blurred.resize(level.image.size());
    if (l > 0) {
      const Level& prev = levels_[static_cast<std::size_t>(l - 1)];
      taps(prev.width, level.width, level.x0, level.wx);
      taps(prev.height, level.height, level.y0, level.wy);
    }
  }
  row_scratch_.resize(static_cast<std::size_t>(width));
  pad_scratch_.resize(static_cast<std::size_t>(width) + 6);
  blur_scratch_.resize(levels_[0].image.size());
}

void ImagePyramid::resizeInto(const Level& from, Level& to) {
  int* row = row_scratch_.data();
  for (int y = 0; y < to.height; ++y) {
    const int y0 = to.y0[static_cast<std::size_t>(y)], wy = to.wy[static_cast<std::size_t>(y)];
    const std::uint8_t* a = from.image.data() + static_cast<std::size_t>(y0) * static_cast<std::size_t>(from.width);
    const std::uint8_t* b = a + from.width;
    for (int x = 0; x < from.width; ++x) row[x] = a[x] * (128 - wy) + b[x] * wy;
    std::uint8_t* out = to.image.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(to.width);
    for (int x = 0; x < to.width; ++x) {
      const int x0 = to.x0[static_cast<std::size_t>(x)], wx = to.wx[static_cast<std::size_t>(x)];
      out[x] = static_cast<std::uint8_t>((row[x0] * (128 - wx) + row[x0 + 1] * wx + (1 << 13)) >> 14);
    }
  }
}

void ImagePyramid::blur(Level& level) {
  const int w = level.width, h = level.height;
  std::uint8_t* pad = pad_scratch_.data();
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = level.image.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    std::memcpy(pad + 3, src, static_cast<std::size_t>(w));
    for (int k = 1; k <= 3; ++k) {
      pad[3 - k] = src[k];
      pad[w + 2 + k] = src[w - 1 - k];
    }
    std::uint16_t* out = blur_scratch_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = pad + x + 3;
      out[x] = static_cast<std::uint16_t>(kTaps[0] * p[0] + kTaps[1] * (p[-1] + p[1]) + kTaps[2] * (p[-2] + p[2]) +
                                          kTaps[3] * (p[-3] + p[3]));
    }
  }
  for (int y = 0; y < h; ++y) {
    const std::uint16_t* r[7];
    for (int k = -3; k <= 3; ++k)
      r[k + 3] = blur_scratch_.data() + static_cast<std::size_t>(reflect(y + k, h)) * static_cast<std::size_t>(w);
    std::uint8_t* out = level.blurred.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) {
      const std::uint32_t v = kTaps[0] * static_cast<std::uint32_t>(r[3][x]) +
                              kTaps[1] * static_cast<std::uint32_t>(r[2][x] + r[4][x]) +
                              kTaps[2] * static_cast<std::uint32_t>(r[1][x] + r[5][x]) +
                              kTaps[3] * static_cast<std::uint32_t>(r[0][x] + r[6][x]);
      out[x] = static_cast<std::uint8_t>((v + 32768u) >> 16);
    }
  }
}

void ImagePyramid::build(const ImageView& image) {
  requireSize(image, width(0), height(0), "image pyramid");
  Level& base = levels_[0];
  for (int y = 0; y < base.height; ++y)
    std::memcpy(base.image.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(base.width), image.row(y),
                static_cast<std::size_t>(base.width));
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    if (l > 0) resizeInto(levels_[l - 1], levels_[l]);
    blur(levels_[l]);
  }
}

}  // namespace dronebee::estimation::slam
