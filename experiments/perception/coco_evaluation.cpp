#include "experiments/perception/coco_evaluation.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

namespace dronebee::experiments {
namespace {

constexpr std::size_t kMaxDetections = 100;
constexpr std::size_t kThresholds = 10;
constexpr std::size_t kRecallPoints = 101;

struct AreaRange {
  double lo, hi;
};
constexpr AreaRange kAllAreas{0.0, 1e10};  // COCO's 1e5 ** 2

/// np.linspace(.5, .95, 10) bit for bit (start + i * step, the last one the stop itself): a
/// hand-made box whose IoU is exactly 0.9 must fall on the side of the threshold it does in
/// pycocotools (its 0.9 is 0.8999999999999999).
std::array<double, kThresholds> iouThresholds() {
  std::array<double, kThresholds> t{};
  const double step = (0.95 - 0.5) / static_cast<double>(kThresholds - 1);
  for (std::size_t i = 0; i < kThresholds; ++i) t[i] = 0.5 + static_cast<double>(i) * step;
  t[kThresholds - 1] = 0.95;
  return t;
}

/// np.linspace(0, 1, 101), likewise.
std::array<double, kRecallPoints> recallPoints() {
  std::array<double, kRecallPoints> r{};
  const double step = 1.0 / static_cast<double>(kRecallPoints - 1);
  for (std::size_t i = 0; i < kRecallPoints; ++i) r[i] = static_cast<double>(i) * step;
  r[kRecallPoints - 1] = 1.0;
  return r;
}

/// pycocotools' bbIou (maskApi.c), operation for operation: a crowd box's union is the
/// detection's own area, so a detection inside a crowd region has IoU 1 with it.
double iou(const CocoBox& d, const CocoBox& g, bool crowd) {
  const double w = std::min(d.x + d.w, g.x + g.w) - std::max(d.x, g.x);
  if (w <= 0) return 0.0;
  const double h = std::min(d.y + d.h, g.y + g.h) - std::max(d.y, g.y);
  if (h <= 0) return 0.0;
  const double inter = w * h;
  const double da = d.w * d.h;
  return inter / (crowd ? da : da + g.w * g.h - inter);
}

/// One image and category: its ground truth, its best detections and their IoUs, which do not
/// depend on the size range.
struct ImageCategory {
  std::vector<const CocoAnnotation*> gt;
  std::vector<const CocoResult*> dt;      // best first, at most kMaxDetections
  std::vector<std::vector<double>> ious;  // [dt][gt]
};

struct Scored {
  double score;
  bool matched;
};

/// evaluateImg: the detections of one image and category at each threshold, the ignored ones
/// left out (COCO keeps them as neither true nor false positives, which gives the same curve).
/// Returns the number of counted ground-truth boxes.
int matchImage(const ImageCategory& ic, const AreaRange& range, const std::array<double, kThresholds>& thresholds,
               std::array<std::vector<Scored>, kThresholds>& out) {
  const std::size_t ng = ic.gt.size();
  std::vector<bool> ignored(ng);
  for (std::size_t g = 0; g < ng; ++g) {
    const CocoAnnotation& a = *ic.gt[g];
    ignored[g] = a.iscrowd || a.area < range.lo || a.area > range.hi;
  }
  // Counted boxes first (a stable order, as COCO's mergesort): the match loop stops at the first
  // ignored box once it holds a counted one.
  std::vector<std::size_t> order(ng);
  for (std::size_t g = 0; g < ng; ++g) order[g] = g;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return !ignored[a] && ignored[b]; });
  int counted = 0;
  for (std::size_t g = 0; g < ng; ++g) counted += !ignored[g];

  for (std::size_t t = 0; t < kThresholds; ++t) {
    std::vector<bool> taken(ng, false);
    for (std::size_t d = 0; d < ic.dt.size(); ++d) {
      double best = std::min(thresholds[t], 1 - 1e-10);
      int m = -1;
      for (const std::size_t g : order) {
        if (taken[g] && !ic.gt[g]->iscrowd) continue;
        if (m > -1 && !ignored[static_cast<std::size_t>(m)] && ignored[g]) break;
        if (ic.ious[d][g] < best) continue;
        best = ic.ious[d][g];
        m = static_cast<int>(g);
      }
      const CocoResult& r = *ic.dt[d];
      if (m >= 0) {
        taken[static_cast<std::size_t>(m)] = true;
        if (ignored[static_cast<std::size_t>(m)]) continue;  // on an ignored box: not scored
        out[t].push_back({r.score, true});
      } else {
        const double area = r.bbox.w * r.bbox.h;           // loadRes's area of a box result
        if (area < range.lo || area > range.hi) continue;  // outside the range, matching nothing
        out[t].push_back({r.score, false});
      }
    }
  }
  return counted;
}

/// accumulate: the mean of the 101-point interpolated precision at each threshold, for one
/// category and size range; nothing where it has no counted ground truth.
std::optional<std::array<double, kThresholds>> categoryAp(const std::vector<const ImageCategory*>& images,
                                                          const AreaRange& range) {
  static const std::array<double, kThresholds> thresholds = iouThresholds();
  static const std::array<double, kRecallPoints> recalls = recallPoints();
  // Per threshold, the detections in image order, each image's best first; then one stable sort
  // by score, as COCO concatenates the images and mergesorts (ties stay in that order).
  std::array<std::vector<Scored>, kThresholds> scored;
  int counted = 0;
  for (const ImageCategory* ic : images) counted += matchImage(*ic, range, thresholds, scored);
  if (counted == 0) return std::nullopt;
  std::array<double, kThresholds> ap{};
  for (std::size_t t = 0; t < kThresholds; ++t) {
    std::vector<Scored>& s = scored[t];
    std::stable_sort(s.begin(), s.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
    std::vector<double> recall(s.size()), precision(s.size());
    double tp = 0, fp = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      (s[k].matched ? tp : fp) += 1;
      recall[k] = tp / counted;
      precision[k] = tp / (fp + tp + DBL_EPSILON);  // np.spacing(1), as COCO guards 0 / 0
    }
    for (std::size_t k = precision.size(); k-- > 1;) precision[k - 1] = std::max(precision[k - 1], precision[k]);
    double sum = 0;
    for (const double r : recalls) {
      const auto at = std::lower_bound(recall.begin(), recall.end(), r);  // searchsorted, side left
      if (at == recall.end()) break;                                      // past the highest recall reached: 0
      sum += precision[static_cast<std::size_t>(at - recall.begin())];
    }
    ap[t] = sum / static_cast<double>(kRecallPoints);
  }
  return ap;
}

/// The figures of one size range: the mean over thresholds `first..last` and over the
/// categories defined there, in percent; -1 when none is.
double summarize(const std::vector<std::array<double, kThresholds>>& per_category, std::size_t first,
                 std::size_t last) {
  if (per_category.empty()) return -1.0;
  double sum = 0;
  for (const auto& ap : per_category)
    for (std::size_t t = first; t <= last; ++t) sum += ap[t];
  return 100.0 * sum / static_cast<double>(per_category.size() * (last - first + 1));
}

}  // namespace

CocoBoxAp evaluateCocoBoxes(const CocoGroundTruth& gt, const std::vector<CocoResult>& results) {
  // COCOeval walks the images in id order and the categories in id order.
  std::set<std::int64_t> image_ids;
  for (const CocoImage& im : gt.images) image_ids.insert(im.id);
  const std::set<std::int64_t> categories(gt.category_ids.begin(), gt.category_ids.end());

  std::map<std::pair<std::int64_t, std::int64_t>, ImageCategory> cells;  // (category, image)
  for (const CocoAnnotation& a : gt.annotations) {
    if (categories.count(a.category_id)) cells[{a.category_id, a.image_id}].gt.push_back(&a);
  }
  for (const CocoResult& r : results) {
    if (!image_ids.count(r.image_id))
      throw std::invalid_argument("a result on image " + std::to_string(r.image_id) +
                                  ", which is not in the ground truth's images");
    if (categories.count(r.category_id)) cells[{r.category_id, r.image_id}].dt.push_back(&r);
  }
  for (auto& [key, ic] : cells) {
    std::stable_sort(ic.dt.begin(), ic.dt.end(),
                     [](const CocoResult* a, const CocoResult* b) { return a->score > b->score; });
    if (ic.dt.size() > kMaxDetections) ic.dt.resize(kMaxDetections);
    ic.ious.assign(ic.dt.size(), std::vector<double>(ic.gt.size()));
    for (std::size_t d = 0; d < ic.dt.size(); ++d)
      for (std::size_t g = 0; g < ic.gt.size(); ++g)
        ic.ious[d][g] = iou(ic.dt[d]->bbox, ic.gt[g]->bbox, ic.gt[g]->iscrowd);
  }

  const auto scoreRange = [&](const AreaRange& range) {
    std::vector<std::array<double, kThresholds>> per_category;
    for (const std::int64_t c : categories) {
      std::vector<const ImageCategory*> images;  // in image id order: the map's
      for (auto it = cells.lower_bound({c, std::numeric_limits<std::int64_t>::min()});
           it != cells.end() && it->first.first == c; ++it)
        images.push_back(&it->second);
      if (auto ap = categoryAp(images, range)) per_category.push_back(*ap);
    }
    return per_category;
  };
  CocoBoxAp out;
  const auto all = scoreRange(kAllAreas);
  out.ap = summarize(all, 0, kThresholds - 1);
  out.ap50 = summarize(all, 0, 0);
  out.ap75 = summarize(all, 5, 5);
  out.ap_small = summarize(scoreRange({0.0, 32.0 * 32.0}), 0, kThresholds - 1);
  out.ap_medium = summarize(scoreRange({32.0 * 32.0, 96.0 * 96.0}), 0, kThresholds - 1);
  out.ap_large = summarize(scoreRange({96.0 * 96.0, 1e10}), 0, kThresholds - 1);
  return out;
}

}  // namespace dronebee::experiments
