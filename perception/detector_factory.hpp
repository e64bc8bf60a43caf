#pragma once
// Which fruit detector runs, by name: what the mission config's `detector:`, `dronebee detect
// --model` and the perception experiment share, so that each names detectors the same way.
#include <memory>
#include <string>
#include <vector>

#include "services/fruit_detector.hpp"

namespace dronebee::perception {

struct DetectorChoice {
  std::string name = "color";  // "color" or "ffd"
  /// The learned detector's weights (TorchScript); empty: the committed model, found as data
  /// files are (perception/models/ffd_apple.pt).
  std::string model;
  /// Detections below this confidence are dropped; negative: the detector's own default.
  double min_confidence = -1.0;
  /// The learned detector's input: the image's longer side is scaled to this many pixels;
  /// 0: the model's own size.
  int input_size = 0;
};

/// The detector names this build knows, for help texts and errors.
std::vector<std::string> detectorNames();

/// Throws std::invalid_argument naming the known detectors for an unknown name, and
/// std::runtime_error naming the file for a model that cannot be read.
std::unique_ptr<services::FruitDetector> makeFruitDetector(const DetectorChoice& choice);

}  // namespace dronebee::perception
