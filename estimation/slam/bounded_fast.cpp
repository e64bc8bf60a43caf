#include "estimation/slam/bounded_fast.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <opencv2/core/hal/intrin.hpp>

namespace dronebee::estimation::slam {
namespace {

// The Bresenham circle of radius 3, pixel 0 at the top, clockwise (x right, y down).
constexpr std::array<int, 16> kDx = {0, 1, 2, 3, 3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1};
constexpr std::array<int, 16> kDy = {-3, -3, -2, -1, 0, 1, 2, 3, 3, 3, 2, 1, 0, -1, -2, -3};

std::array<std::ptrdiff_t, 16> circleOffsets(std::ptrdiff_t stride) {
  std::array<std::ptrdiff_t, 16> off{};
  for (std::size_t i = 0; i < 16; ++i) off[i] = kDy[i] * stride + kDx[i];
  return off;
}

}  // namespace

BoundedFast::BoundedFast(const FastParams& params)
    : table_(params.arc_min, params.arc_max), threshold_(params.threshold), compass_run_(params.arc_min / 4) {
  if (params.threshold < 1 || params.threshold > 254) throw std::invalid_argument("FAST threshold must be in [1, 254]");
}

ArcMasks BoundedFast::masksAt(const ImageView& image, int x, int y) const {
  const std::uint8_t* p = image.row(y) + x;
  const int c = *p;
  ArcMasks m;
  for (std::size_t i = 0; i < 16; ++i) {
    const int v = p[kDy[i] * image.stride + kDx[i]];
    if (v > c + threshold_) m.bright = static_cast<std::uint16_t>(m.bright | (1u << i));
    if (v < c - threshold_) m.dark = static_cast<std::uint16_t>(m.dark | (1u << i));
  }
  return m;
}

bool BoundedFast::isCorner(const ImageView& image, int x, int y) const {
  const ArcMasks m = masksAt(image, x, y);
  return table_.accepts(m.bright) || table_.accepts(m.dark);
}

int BoundedFast::scoreAt(const std::uint8_t* p, std::ptrdiff_t stride) const {
  const int c = *p, hi = c + threshold_, lo = c - threshold_;
  std::array<int, 16> v{};
  unsigned bright = 0, dark = 0;
  for (std::size_t i = 0; i < 16; ++i) {
    v[i] = p[kDy[i] * stride + kDx[i]];
    bright |= static_cast<unsigned>(v[i] > hi) << i;
    dark |= static_cast<unsigned>(v[i] < lo) << i;
  }
  int score = 0;
  if (table_.accepts(static_cast<std::uint16_t>(bright))) {
    for (std::size_t i = 0; i < 16; ++i)
      if (bright & (1u << i)) score += v[i] - hi;
  }
  if (table_.accepts(static_cast<std::uint16_t>(dark))) {
    int s = 0;
    for (std::size_t i = 0; i < 16; ++i)
      if (dark & (1u << i)) s += lo - v[i];
    score = std::max(score, s);
  }
  return score;
}

void BoundedFast::detect(const ImageView& image, int border, std::vector<Corner>& out) const {
  out.clear();
  if (border < 3) throw std::invalid_argument("FAST border must be >= 3 (the circle's radius)");
  const int x_end = image.width - border, y_end = image.height - border;
  if (image.empty() || x_end <= border || y_end <= border) return;
  const std::ptrdiff_t stride = image.stride;
  const std::array<std::ptrdiff_t, 16> off = circleOffsets(stride);
  // The compass test needs `compass_run_` cyclically adjacent compass pixels on one side. It
  // runs on 16 pixels at once where SIMD is there; a pixel failing it cannot be a corner.
  auto compassPasses = [&](unsigned b, unsigned d) {  // 4-bit masks of compass pixels 0, 4, 8, 12
    auto run = [&](unsigned m) {
      switch (compass_run_) {
        case 0:
          return true;
        case 1:
          return m != 0;
        case 2:
          return (m & ((m >> 1) | (m << 3))) != 0;
        case 3:
          return (m & ((m >> 1) | (m << 3)) & ((m >> 2) | (m << 2))) != 0;
        default:
          return m == 15u;
      }
    };
    return run(b & 15u) || run(d & 15u);
  };
  for (int y = border; y < y_end; ++y) {
    const std::uint8_t* row = image.row(y);
    int x = border;
#if CV_SIMD128
    if (compass_run_ > 0) {
      const cv::v_uint8x16 vt = cv::v_setall_u8(static_cast<std::uint8_t>(threshold_));
      alignas(16) std::uint8_t lanes[16];
      for (; x + 16 <= x_end; x += 16) {
        const std::uint8_t* p = row + x;
        const cv::v_uint8x16 c = cv::v_load(p);
        const cv::v_uint8x16 hi = c + vt, lo = c - vt;  // saturating, so 255 + t stays "nothing brighter"
        const cv::v_uint8x16 p0 = cv::v_load(p + off[0]), p4 = cv::v_load(p + off[4]);
        const cv::v_uint8x16 p8 = cv::v_load(p + off[8]), p12 = cv::v_load(p + off[12]);
        const cv::v_uint8x16 b0 = p0 > hi, b4 = p4 > hi, b8 = p8 > hi, b12 = p12 > hi;
        const cv::v_uint8x16 d0 = p0 < lo, d4 = p4 < lo, d8 = p8 < lo, d12 = p12 < lo;
        cv::v_uint8x16 pass;
        if (compass_run_ == 1) {
          pass = b0 | b4 | b8 | b12 | d0 | d4 | d8 | d12;
        } else {
          // Two adjacent; three or four (rare settings) are decided per lane below.
          pass = (b0 & b4) | (b4 & b8) | (b8 & b12) | (b12 & b0) | (d0 & d4) | (d4 & d8) | (d8 & d12) | (d12 & d0);
        }
        if (!cv::v_check_any(pass)) continue;
        cv::v_store_aligned(lanes, pass);
        for (int i = 0; i < 16; ++i) {
          if (lanes[i] == 0) continue;
          if (compass_run_ > 2) {
            const std::uint8_t* q = p + i;
            const int cc = *q;
            unsigned b = 0, d = 0;
            for (unsigned k = 0; k < 4; ++k) {
              const int v = q[off[4 * k]];
              b |= static_cast<unsigned>(v > cc + threshold_) << k;
              d |= static_cast<unsigned>(v < cc - threshold_) << k;
            }
            if (!compassPasses(b, d)) continue;
          }
          const int s = scoreAt(p + i, stride);
          if (s > 0) out.push_back(Corner{x + i, y, s});
        }
      }
    }
#endif
    for (; x < x_end; ++x) {
      const std::uint8_t* p = row + x;
      const int c = *p;
      unsigned b = 0, d = 0;
      for (unsigned k = 0; k < 4; ++k) {
        const int v = p[off[4 * k]];
        b |= static_cast<unsigned>(v > c + threshold_) << k;
        d |= static_cast<unsigned>(v < c - threshold_) << k;
      }
      if (!compassPasses(b, d)) continue;
      const int s = scoreAt(p, stride);
      if (s > 0) out.push_back(Corner{x, y, s});
    }
  }
}

}  // namespace dronebee::estimation::slam
