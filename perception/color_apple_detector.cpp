#include "perception/color_apple_detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace dronebee::perception {

using services::FruitDetection;

void requireRgb(const services::Image& rgb, const char* who) {
  if (rgb.channels != 3 || rgb.width <= 0 || rgb.height <= 0 ||
      rgb.data.size() != static_cast<std::size_t>(rgb.width) * rgb.height * 3) {
    throw std::invalid_argument(std::string(who) + ": expected a non-empty RGB image (3 channels), got " +
                                std::to_string(rgb.width) + "x" + std::to_string(rgb.height) + "x" +
                                std::to_string(rgb.channels) + " with " + std::to_string(rgb.data.size()) +
                                " bytes");
  }
}

namespace {

struct Blob {
  int x0, y0, x1, y1;  // inclusive
  int area = 0;
  int strong = 0;
  double contrast_sum = 0;  // sum of (R - max(G, B)) / R over the blob
  int w() const { return x1 - x0 + 1; }
  int h() const { return y1 - y0 + 1; }
};

// An apple's outline from its box: the longer side is its diameter unless the box is cut by the
// image border, in which case the side along the border is (the other is truncated).
void fitCircle(const Blob& b, int width, int height, FruitDetection& d) {
  const bool cut_x = b.x0 == 0 || b.x1 == width - 1;
  const bool cut_y = b.y0 == 0 || b.y1 == height - 1;
  double r = 0.5 * std::max(b.w(), b.h());
  if (cut_x && !cut_y) r = 0.5 * b.h();
  if (cut_y && !cut_x) r = 0.5 * b.w();
  d.radius_px = r;
  d.center_x = 0.5 * (b.x0 + b.x1);
  d.center_y = 0.5 * (b.y0 + b.y1);
  if (cut_x && !cut_y) d.center_x = b.x0 == 0 ? b.x1 - r + 0.5 : b.x0 + r - 0.5;
  if (cut_y && !cut_x) d.center_y = b.y0 == 0 ? b.y1 - r + 0.5 : b.y0 + r - 0.5;
}

// Round on its own: a box near square, well filled by the disc it spans.
bool complete(const Blob& b) {
  const double aspect = static_cast<double>(std::min(b.w(), b.h())) / std::max(b.w(), b.h());
  const double r = 0.5 * std::max(b.w(), b.h());
  return aspect > 0.8 && b.area > 0.55 * M_PI * r * r;
}

Blob unite(const Blob& a, const Blob& b) {
  Blob u;
  u.x0 = std::min(a.x0, b.x0);
  u.y0 = std::min(a.y0, b.y0);
  u.x1 = std::max(a.x1, b.x1);
  u.y1 = std::max(a.y1, b.y1);
  u.area = a.area + b.area;
  u.strong = a.strong + b.strong;
  u.contrast_sum = a.contrast_sum + b.contrast_sum;
  return u;
}

bool shouldJoin(const Blob& a, const Blob& b, double max_gap) {
  if (complete(a) && complete(b)) return false;  // two round blobs are two apples
  const Blob u = unite(a, b);
  const int size = std::max(u.w(), u.h());
  const int gap_x = std::max(0, std::max(a.x0, b.x0) - std::min(a.x1, b.x1) - 1);
  const int gap_y = std::max(0, std::max(a.y0, b.y0) - std::min(a.y1, b.y1) - 1);
  if (std::max(gap_x, gap_y) > max_gap * size) return false;
  // A piece cut off by a leaf still spans the apple's diameter in at least one direction, so the
  // bigger piece's longer side bounds the union; two apples side by side fail this.
  const int piece = std::max({a.w(), a.h(), b.w(), b.h()});
  if (size > 1.15 * piece + 1) return false;
  // The union must still look like one apple: near square and reasonably filled by its disc.
  const double aspect = static_cast<double>(std::min(u.w(), u.h())) / size;
  const double r = 0.5 * size;
  return aspect > 0.7 && u.area > 0.3 * M_PI * r * r;
}

}  // namespace

ColorAppleDetector::ColorAppleDetector(ColorDetectorParams params) : params_(params) {}

std::vector<FruitDetection> ColorAppleDetector::detect(const services::Image& rgb) {
  requireRgb(rgb, "ColorAppleDetector::detect");
  const int w = rgb.width, h = rgb.height;
  cv::Mat weak(h, w, CV_8U), contrast(h, w, CV_32F);
  std::vector<std::uint8_t> strong(static_cast<std::size_t>(w) * h);
  const std::uint8_t* px = rgb.data.data();
  for (int y = 0; y < h; ++y) {
    auto* wrow = weak.ptr<std::uint8_t>(y);
    auto* crow = contrast.ptr<float>(y);
    for (int x = 0; x < w; ++x, px += 3) {
      const SkinClass c = classifySkin(px[0], px[1], px[2], params_.color);
      wrow[x] = c == SkinClass::kNone ? 0 : 255;
      strong[static_cast<std::size_t>(y * w + x)] = c == SkinClass::kStrong;
      crow[x] = c == SkinClass::kNone ? 0.0f
                                      : static_cast<float>(px[0] - std::max(px[1], px[2])) / px[0];
    }
  }
  // Close pin-holes (specular highlights, lenticels) so an apple is one blob, not a ring.
  cv::morphologyEx(weak, weak, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(weak, labels, stats, centroids, 8, CV_32S);
  std::vector<Blob> blobs(static_cast<std::size_t>(n));
  for (int i = 1; i < n; ++i) {
    Blob& b = blobs[static_cast<std::size_t>(i)];
    b.x0 = stats.at<int>(i, cv::CC_STAT_LEFT);
    b.y0 = stats.at<int>(i, cv::CC_STAT_TOP);
    b.x1 = b.x0 + stats.at<int>(i, cv::CC_STAT_WIDTH) - 1;
    b.y1 = b.y0 + stats.at<int>(i, cv::CC_STAT_HEIGHT) - 1;
    b.area = stats.at<int>(i, cv::CC_STAT_AREA);
  }
  for (int y = 0; y < h; ++y) {
    const int* lrow = labels.ptr<int>(y);
    const float* crow = contrast.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      if (lrow[x] == 0) continue;
      Blob& b = blobs[static_cast<std::size_t>(lrow[x])];
      b.strong += strong[static_cast<std::size_t>(y * w + x)];
      b.contrast_sum += crow[x];
    }
  }
  // Hysteresis: only blobs seeded by strong red survive.
  std::vector<Blob> kept;
  for (int i = 1; i < n; ++i) {
    const Blob& b = blobs[static_cast<std::size_t>(i)];
    if (b.strong >= params_.min_strong_pixels) kept.push_back(b);
  }
  // Rejoin fragments of one apple (a leaf or stem across it), biggest first, until stable.
  std::sort(kept.begin(), kept.end(), [](const Blob& a, const Blob& b) { return a.area > b.area; });
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t a = 0; a < kept.size() && !joined; ++a) {
      for (std::size_t b = a + 1; b < kept.size() && !joined; ++b) {
        if (shouldJoin(kept[a], kept[b], params_.merge_gap)) {
          kept[a] = unite(kept[a], kept[b]);
          kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(b));
          joined = true;
        }
      }
    }
  }
  std::vector<FruitDetection> out;
  for (const Blob& b : kept) {
    if (b.area < params_.min_area) continue;
    const double aspect = static_cast<double>(std::min(b.w(), b.h())) / std::max(b.w(), b.h());
    if (aspect < params_.min_aspect) continue;
    FruitDetection d;
    d.x_min = b.x0;
    d.y_min = b.y0;
    d.x_max = b.x1;
    d.y_max = b.y1;
    fitCircle(b, w, h, d);
    // Confidence: colour (mean red contrast), roundness (fill of the fitted disc) and size, each
    // in 0..1; a product, so one bad cue is enough to doubt a blob.
    const double colour = std::clamp((b.contrast_sum / b.area - 0.15) / 0.35, 0.0, 1.0);
    const double disc = M_PI * d.radius_px * d.radius_px;
    const double fill = std::clamp(b.area / disc / 0.7, 0.0, 1.0);
    const double size = 1.0 - std::exp(-b.area / 40.0);
    d.confidence = colour * (0.3 + 0.7 * fill) * (0.4 + 0.6 * aspect) * size;
    if (d.confidence >= params_.min_confidence) out.push_back(d);
  }
  std::sort(out.begin(), out.end(),
            [](const FruitDetection& a, const FruitDetection& b) { return a.confidence > b.confidence; });
  return out;
}

}  // namespace dronebee::perception
