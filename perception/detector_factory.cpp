#include "perception/detector_factory.hpp"

#include <stdexcept>

#include "perception/color_apple_detector.hpp"

namespace dronebee::perception {

std::vector<std::string> detectorNames() { return {"color"}; }

std::unique_ptr<services::FruitDetector> makeFruitDetector(const DetectorChoice& choice) {
  if (choice.name == "color") {
    ColorDetectorParams params;
    if (choice.min_confidence >= 0) params.min_confidence = choice.min_confidence;
    return std::make_unique<ColorAppleDetector>(params);
  }
  std::string known;
  for (const auto& n : detectorNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown detector '" + choice.name + "' (available: " + known + ")");
}

}  // namespace dronebee::perception
