#pragma once
// The fruit detector contract: one RGB image in, apple boxes with a confidence out. The colour and
// shape detector (perception/color_apple_detector.hpp) and the learned FFD detector
// (perception/ffd_detector.hpp) implement it, so leaves and the instance map never know which one
// runs.
#include <string>
#include <vector>

#include "services/sensor_data.hpp"

namespace dronebee::services {

/// One apple in one image. Pixel coordinates follow OpenCV: the centre of the top-left pixel is
/// (0, 0); box bounds are inclusive pixel indices, as in services::AppleBox, so that scoring
/// against ground truth needs no conversion.
struct FruitDetection {
  int x_min = 0, y_min = 0, x_max = 0, y_max = 0;  // box of the visible part, px, inclusive
  double confidence = 0.0;                         // 0..1, higher = more likely an apple
  /// The apple's outline as a circle (px). For an unoccluded apple it matches the box; for a
  /// partly hidden one it is the detector's best guess of the whole fruit, which depth-to-3-D
  /// needs to find the sphere's centre. radius_px <= 0: the detector gives none (use the box).
  double center_x = 0.0, center_y = 0.0, radius_px = 0.0;

  int width() const { return x_max - x_min + 1; }
  int height() const { return y_max - y_min + 1; }
};

class FruitDetector {
 public:
  virtual ~FruitDetector() = default;
  /// Detections in `rgb` (channels = 3, RGB), best first. Throws std::invalid_argument on an
  /// image it cannot read (wrong channel count, empty, size mismatch with its buffer).
  virtual std::vector<FruitDetection> detect(const Image& rgb) = 0;
  /// Short name for logs and reports ("color", "ffd").
  virtual std::string name() const = 0;
};

}  // namespace dronebee::services
