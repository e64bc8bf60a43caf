#include "experiments/perception/detection_metrics.hpp"

#include <algorithm>

namespace dronebee::experiments {

using services::AppleBox;
using services::FruitDetection;

double iou(const FruitDetection& d, const AppleBox& g) {
  const int ix = std::min(d.x_max, g.x_max) - std::max(d.x_min, g.x_min) + 1;
  const int iy = std::min(d.y_max, g.y_max) - std::max(d.y_min, g.y_min) + 1;
  if (ix <= 0 || iy <= 0) return 0.0;
  const double inter = static_cast<double>(ix) * iy;
  const double ad = static_cast<double>(d.width()) * d.height();
  const double ag = static_cast<double>(g.x_max - g.x_min + 1) * (g.y_max - g.y_min + 1);
  return inter / (ad + ag - inter);
}

std::vector<SizeRange> defaultSizeRanges() {
  return {{"all", 0, 1e18}, {"tiny", 0, 15 * 15}, {"small", 15 * 15, 32 * 32}, {"large", 32 * 32, 1e18}};
}

namespace {

double boxArea(const AppleBox& g) {
  return static_cast<double>(g.x_max - g.x_min + 1) * (g.y_max - g.y_min + 1);
}

bool inRange(double area, const SizeRange& r) {
  return area >= r.min_area && area < r.max_area;
}

}  // namespace

DetectionEvaluator::DetectionEvaluator(int min_visible_pixels, double operating_confidence)
    : min_visible_pixels_(min_visible_pixels), operating_confidence_(operating_confidence) {}

void DetectionEvaluator::addFrame(const std::vector<FruitDetection>& detections, const std::vector<AppleBox>& truth) {
  frames_.push_back({detections, truth});
  for (const AppleBox& g : truth) ignored_ += g.visible_pixels < min_visible_pixels_;
}

double DetectionEvaluator::averagePrecision(const SizeRange& range, double t, DetectionScores* at_op) const {
  struct Hit {
    double conf;
    bool tp;
  };
  std::vector<Hit> hits;
  int positives = 0;
  for (const Frame& f : frames_) {
    std::vector<bool> ignore(f.truth.size()), taken(f.truth.size(), false);
    for (std::size_t g = 0; g < f.truth.size(); ++g) {
      ignore[g] = f.truth[g].visible_pixels < min_visible_pixels_ || !inRange(boxArea(f.truth[g]), range);
      positives += !ignore[g];
    }
    std::vector<FruitDetection> dets = f.dets;
    std::stable_sort(dets.begin(), dets.end(),
                     [](const FruitDetection& a, const FruitDetection& b) { return a.confidence > b.confidence; });
    for (const FruitDetection& d : dets) {
      // Best unmatched counted box first; an ignored box only absorbs what matches nothing else.
      // Every box, ignored or not, is matched at most once, as COCO's evaluateImg does for all
      // but crowd regions (none here): a second detection on an ignored box is a false positive,
      // else a detector could repeat its boxes on small apples at no cost.
      int best = -1, best_ignored = -1;
      double best_iou = t, best_iou_ignored = t;
      for (std::size_t g = 0; g < f.truth.size(); ++g) {
        if (taken[g]) continue;
        const double o = iou(d, f.truth[g]);
        if (ignore[g]) {
          if (o >= best_iou_ignored) best_iou_ignored = o, best_ignored = static_cast<int>(g);
        } else if (o >= best_iou) {
          best_iou = o;
          best = static_cast<int>(g);
        }
      }
      if (best >= 0) {
        taken[static_cast<std::size_t>(best)] = true;
        hits.push_back({d.confidence, true});
      } else if (best_ignored >= 0) {
        taken[static_cast<std::size_t>(best_ignored)] = true;  // neither right nor wrong
      } else if (inRange(static_cast<double>(d.width()) * d.height(), range)) {
        hits.push_back({d.confidence, false});
      }
    }
  }
  std::stable_sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.conf > b.conf; });
  std::vector<double> prec, rec;
  int tp = 0, fp = 0;
  for (const Hit& h : hits) {
    (h.tp ? tp : fp) += 1;
    prec.push_back(static_cast<double>(tp) / (tp + fp));
    rec.push_back(positives > 0 ? static_cast<double>(tp) / positives : 0.0);
    if (at_op && h.conf >= operating_confidence_) {
      at_op->detections = tp + fp;
      at_op->precision = prec.back();
      at_op->recall = rec.back();
    }
  }
  if (at_op) at_op->ground_truth = positives;
  if (positives == 0) return 0.0;
  // Interpolated precision: the best precision at any recall >= r, sampled at r = 0, 0.01, ..., 1.
  for (std::size_t i = prec.size(); i-- > 1;) prec[i - 1] = std::max(prec[i - 1], prec[i]);
  double sum = 0;
  std::size_t k = 0;
  for (int s = 0; s <= 100; ++s) {
    const double r = s / 100.0;
    while (k < rec.size() && rec[k] < r) ++k;
    sum += k < rec.size() ? prec[k] : 0.0;
  }
  return sum / 101.0;
}

DetectionScores DetectionEvaluator::score(const SizeRange& range) const {
  DetectionScores s;
  s.range = range.name;
  s.ap50 = averagePrecision(range, 0.5, &s);
  double sum = 0;
  for (int i = 0; i < 10; ++i) sum += averagePrecision(range, 0.5 + 0.05 * i, nullptr);
  s.ap50_95 = sum / 10.0;
  return s;
}

}  // namespace dronebee::experiments
