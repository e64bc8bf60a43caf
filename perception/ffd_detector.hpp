#pragma once
// The learned fruit detector: FFD (the paper's single-stage, anchor-free, NMS-free network,
// training/ffd/model.py) run by libtorch on the CPU. The model is a frozen TorchScript file with a
// sidecar JSON beside it (same name, .json: {"format": "dronebee-ffd-1", "input_size",
// "multiple", "pad_value", "score_threshold"}) that says how it was trained to be fed. The image is
// scaled and padded as perception/ffd_geometry.hpp says; the network's one-to-one queries need no
// NMS. libtorch and OpenCV stay in the .cpp: this header is included where build time matters.
#include <memory>
#include <string>
#include <vector>

#include "services/fruit_detector.hpp"

namespace dronebee::perception {

/// What the sidecar of a model says.
struct FfdSidecar {
  int input_size = 320;  // px, the longer side of the network's input
  int multiple = 32;     // the input is padded right and bottom to a multiple of this
  double pad_value = 0.5;
  double score_threshold = 0.3;
};

/// The sidecar of `model_path` (its extension replaced by .json). Throws std::runtime_error naming
/// the sidecar when it is missing, unreadable, not JSON, of another format or out of range.
FfdSidecar loadFfdSidecar(const std::string& model_path);

struct FfdOptions {
  std::string model;  // the TorchScript file; its sidecar lies beside it
  /// libtorch's intra-op threads. It is a process-wide setting: the detector sets it before each
  /// forward pass, so the last detector to run decides for the others too.
  int threads = 1;
  double min_confidence = -1.0;  // negative: the sidecar's score_threshold
  int input_size = 0;            // 0: the sidecar's
};

class FfdDetector : public services::FruitDetector {
 public:
  static constexpr std::size_t kMaxDetections = 100;

  /// Loads and optimizes the model and runs it once on a blank input, so that a file that loads
  /// but does not return (scores [1, N], boxes [1, N, 4]) fails here and the first frame does not
  /// pay for the optimizer's first run. Throws std::invalid_argument for options out of range and
  /// std::runtime_error naming the file for a missing, unreadable or wrong model or sidecar.
  explicit FfdDetector(const FfdOptions& options);
  ~FfdDetector() override;
  FfdDetector(const FfdDetector&) = delete;
  FfdDetector& operator=(const FfdDetector&) = delete;

  /// Throws std::invalid_argument for an empty image, one of other than 3 channels or one whose
  /// buffer does not hold width x height x 3 bytes.
  std::vector<services::FruitDetection> detect(const services::Image& rgb) override;
  std::string name() const override { return "ffd"; }

  double minConfidence() const;
  int inputSize() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dronebee::perception
