#include "perception/ffd_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dronebee::perception {

FfdInputGeometry ffdInputGeometry(int width, int height, int input_size, int multiple) {
  if (width <= 0 || height <= 0 || input_size <= 0 || multiple <= 0) {
    throw std::invalid_argument("ffdInputGeometry: sizes must be positive, got image " + std::to_string(width) + "x" +
                                std::to_string(height) + ", input size " + std::to_string(input_size) + ", multiple " +
                                std::to_string(multiple));
  }
  FfdInputGeometry g;
  g.width = width;
  g.height = height;
  const int longer = std::max(width, height);
  const double s = static_cast<double>(input_size) / longer;
  // The longer side is exactly the input size; the shorter one rounded to the nearest pixel (at
  // least one), as the training's resize does.
  const auto shorter = [s](int v) { return std::max(1, static_cast<int>(std::lround(v * s))); };
  g.resized_width = width == longer ? input_size : shorter(width);
  g.resized_height = height == longer ? input_size : shorter(height);
  const auto up = [multiple](int v) { return (v + multiple - 1) / multiple * multiple; };
  g.padded_width = up(g.resized_width);
  g.padded_height = up(g.resized_height);
  g.scale_x = static_cast<double>(g.resized_width) / width;
  g.scale_y = static_cast<double>(g.resized_height) / height;
  return g;
}

services::FruitDetection ffdDetection(const FfdInputGeometry& g, const FfdRawBox& box) {
  const double w = g.width, h = g.height;
  const double x1 = std::clamp(box.x1 / g.scale_x, 0.0, w);
  const double x2 = std::clamp(box.x2 / g.scale_x, 0.0, w);
  const double y1 = std::clamp(box.y1 / g.scale_y, 0.0, h);
  const double y2 = std::clamp(box.y2 / g.scale_y, 0.0, h);
  services::FruitDetection d;
  // Pixel i covers [i, i + 1): a box edge inside a pixel takes that pixel in.
  d.x_min = std::clamp(static_cast<int>(std::floor(x1)), 0, g.width - 1);
  d.y_min = std::clamp(static_cast<int>(std::floor(y1)), 0, g.height - 1);
  d.x_max = std::clamp(static_cast<int>(std::ceil(x2)) - 1, d.x_min, g.width - 1);
  d.y_max = std::clamp(static_cast<int>(std::ceil(y2)) - 1, d.y_min, g.height - 1);
  d.confidence = box.score;
  // Continuous coordinates put pixel i's centre at i + 0.5, FruitDetection at i.
  d.center_x = 0.5 * (x1 + x2) - 0.5;
  d.center_y = 0.5 * (y1 + y2) - 0.5;
  d.radius_px = 0.5 * std::max(x2 - x1, y2 - y1);
  return d;
}

std::vector<services::FruitDetection> ffdDetections(const FfdInputGeometry& g, const float* scores, const float* boxes,
                                                    std::size_t n, double min_confidence, std::size_t max_detections) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i) {
    const float* b = boxes + 4 * i;
    // A NaN score fails the comparison; a non-finite box has no pixels to name.
    if (!(scores[i] >= min_confidence)) continue;
    if (!std::isfinite(b[0]) || !std::isfinite(b[1]) || !std::isfinite(b[2]) || !std::isfinite(b[3])) continue;
    kept.push_back(i);
  }
  std::stable_sort(kept.begin(), kept.end(), [scores](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  if (kept.size() > max_detections) kept.resize(max_detections);
  std::vector<services::FruitDetection> out;
  out.reserve(kept.size());
  for (std::size_t i : kept) {
    const float* b = boxes + 4 * i;
    out.push_back(ffdDetection(g, {b[0], b[1], b[2], b[3], scores[i]}));
  }
  return out;
}

}  // namespace dronebee::perception
