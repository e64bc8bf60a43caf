#pragma once
// Which fruit detector runs, by name: what the mission config's `detector:`, `dronebee detect
// --model` and the perception experiment share, so that each names detectors the same way.
#include <memory>
#include <string>
#include <vector>

#include "services/fruit_detector.hpp"

namespace dronebee::perception {

/// The committed FFD model, relative to the repository (its sidecar beside it, .json). Perception
/// looks up no data files: callers find it as they find every data file
/// (runtime::resolveDetectorModel).
inline constexpr const char* kFfdCommittedModel = "perception/models/ffd_apple.pt";

struct DetectorChoice {
  std::string name = "color";  // "color" or "ffd"
  /// The learned detector's weights (TorchScript), a path as it is opened; callers resolve an
  /// empty one to kFfdCommittedModel.
  std::string model;
  /// Detections below this confidence are dropped; negative: the detector's own default.
  double min_confidence = -1.0;
  /// The learned detector's input: the image's longer side is scaled to this many pixels;
  /// 0: the model's own size.
  int input_size = 0;
  /// The learned detector's libtorch threads.
  int threads = 1;
};

/// The detector names this build knows, for help texts and errors.
std::vector<std::string> detectorNames();

/// Throws std::invalid_argument naming the known detectors for an unknown name (or for "ffd"
/// without a model file), and std::runtime_error naming the file for a model that cannot be read.
std::unique_ptr<services::FruitDetector> makeFruitDetector(const DetectorChoice& choice);

}  // namespace dronebee::perception
