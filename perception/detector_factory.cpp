#include "perception/detector_factory.hpp"

#include <stdexcept>

#include "perception/color_apple_detector.hpp"
#include "perception/ffd_detector.hpp"

namespace dronebee::perception {

std::vector<std::string> detectorNames() {
  return {"color", "ffd"};
}

std::unique_ptr<services::FruitDetector> makeFruitDetector(const DetectorChoice& choice) {
  if (choice.name == "color") {
    ColorDetectorParams params;
    if (choice.min_confidence >= 0) params.min_confidence = choice.min_confidence;
    return std::make_unique<ColorAppleDetector>(params);
  }
  if (choice.name == "ffd") {
    if (choice.model.empty()) {
      throw std::invalid_argument(std::string("detector 'ffd' needs its model file (the committed one is ") +
                                  kFfdCommittedModel + ")");
    }
    FfdOptions o;
    o.model = choice.model;
    o.threads = choice.threads;
    o.min_confidence = choice.min_confidence;
    o.input_size = choice.input_size;
    return std::make_unique<FfdDetector>(o);
  }
  std::string known;
  for (const auto& n : detectorNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown detector '" + choice.name + "' (available: " + known + ")");
}

}  // namespace dronebee::perception
