#pragma once
// Scoring detections against the simulator's ground-truth boxes, COCO-style: greedy matching by
// confidence at an IoU threshold, average precision from the 101-point interpolated
// precision-recall curve, AP50 and AP at IoU 0.5:0.95, and a breakdown by apple size in pixels.
// Ground-truth apples that show too few pixels to be found by anyone, and apples outside the
// size range scored, are "ignore" boxes (COCO's ignore flag, not its crowd regions): missing them
// costs nothing and the one detection matched to each is neither right nor wrong; like any box,
// an ignored box is matched at most once, so a duplicate on it is a false positive (as in COCO).
#include <string>
#include <vector>

#include "services/fruit_detector.hpp"
#include "services/ground_truth.hpp"

namespace dronebee::experiments {

double iou(const services::FruitDetection& d, const services::AppleBox& g);

struct SizeRange {
  std::string name;
  double min_area = 0, max_area = 1e18;  // box area, px^2 (w * h of the ground-truth box)
};

/// The paper's "tiny" (under 15 x 15 px), then small and large.
std::vector<SizeRange> defaultSizeRanges();

struct DetectionScores {
  std::string range;
  int ground_truth = 0;  // counted boxes (not ignored) in the range
  int detections = 0;    // at the operating confidence, matched or false, in the range
  double precision = 0;  // at IoU 0.5 and the operating confidence
  double recall = 0;
  double ap50 = 0;
  double ap50_95 = 0;
};

class DetectionEvaluator {
 public:
  /// `min_visible_pixels`: ground truth showing fewer is ignored. `operating_confidence`: the
  /// threshold at which precision and recall are quoted.
  explicit DetectionEvaluator(int min_visible_pixels = 25, double operating_confidence = 0.3);
  void addFrame(const std::vector<services::FruitDetection>& detections, const std::vector<services::AppleBox>& truth);
  DetectionScores score(const SizeRange& range) const;
  int ignoredBoxes() const { return ignored_; }

 private:
  struct Frame {
    std::vector<services::FruitDetection> dets;
    std::vector<services::AppleBox> truth;
  };
  double averagePrecision(const SizeRange& range, double iou_threshold, DetectionScores* at_op) const;
  std::vector<Frame> frames_;
  int min_visible_pixels_;
  double operating_confidence_;
  int ignored_ = 0;
};

}  // namespace dronebee::experiments
