#pragma once
// The first apple detector: colour and shape, no learning. Pixels are classified as apple skin by
// channel ratios (apple_color.hpp), blobs are grown by hysteresis (weak skin pixels joined to at
// least a few unmistakably red ones, so the yellowish tops stay with their apple but wood and
// stems do not start blobs) from solid cores only (so the speckle of a wall poster near the skin
// thresholds neither grows an apple's box nor bridges two apples), fragments of one apple split
// by a leaf or stem are joined again (by their boxes, or when they lie on one circle), and each blob is scored by its
// colour, roundness (of the part of its disc inside the image) and size. One set of parameters for every world: nothing
// here is tuned per scene.
#include <string>
#include <vector>

#include "perception/apple_color.hpp"
#include "services/fruit_detector.hpp"

namespace dronebee::perception {

struct ColorDetectorParams {
  AppleColorParams color;
  int min_area = 8;           // px, smaller blobs are noise (an apple 2.5 m away still has ~30)
  int min_strong_pixels = 3;  // px of strong red a blob needs
  double min_aspect = 0.25;   // min(w, h) / max(w, h) of a blob's box
  double min_confidence = 0.05;
  /// Fragments join when the gap between their boxes is at most this x the union's size and at
  /// least one of them is incomplete (not round on its own), or at any gap when they lie on one
  /// circle (slivers on both sides of a leaf; a weak-skin piece joins only that way).
  double merge_gap = 0.5;
};

class ColorAppleDetector : public services::FruitDetector {
 public:
  explicit ColorAppleDetector(ColorDetectorParams params = {});
  std::vector<services::FruitDetection> detect(const services::Image& rgb) override;
  std::string name() const override { return "color"; }
  const ColorDetectorParams& params() const { return params_; }

 private:
  ColorDetectorParams params_;
};

/// Throws std::invalid_argument unless `rgb` is a non-empty 3-channel image of consistent size.
void requireRgb(const services::Image& rgb, const char* who);

}  // namespace dronebee::perception
