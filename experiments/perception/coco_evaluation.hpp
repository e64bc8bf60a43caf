#pragma once
// COCO box AP, as pycocotools' COCOeval (iouType "bbox") computes it, so that a figure from
// `dronebee detect --coco` is the figure anyone else's COCO tooling gives for the same files:
//   - IoU thresholds 0.50:0.05:0.95 (numpy's linspace values), boxes [x, y, w, h] with no +1;
//   - per image and category the best 100 detections by score (ties: the results' order);
//   - greedy matching per image in descending score, each detection to the unmatched ground truth
//     of highest IoU >= the threshold, counted boxes before ignored ones: a detection takes an
//     ignored box only when no counted box is left above the threshold;
//   - crowd boxes (iscrowd) are ignored boxes whose IoU is the intersection over the
//     detection's own area, and may take any number of detections; a detection on an ignored
//     box is neither right nor wrong, a second one on a counted box is a false positive;
//   - size ranges by the ground truth's `area` field, inclusive at both ends as COCO's are
//     (all [0, 1e10], small [0, 32^2], medium [32^2, 96^2], large [96^2, 1e10]): boxes outside
//     are ignored, and so are detections outside that match nothing;
//   - precision made monotone from the right and sampled at recall 0:0.01:1 (101 points, 0 past
//     the highest recall), averaged over thresholds, then over the categories that have counted
//     ground truth in that range.
// Where pycocotools needs a field the file lacks, this takes what ../shared/tools/coco_ap.py
// takes: `area` defaults to w * h, `iscrowd` to 0.
#include <vector>

#include "experiments/perception/coco_json.hpp"

namespace dronebee::experiments {

/// COCO's summary figures at 100 detections per image, in percent; -1 where no category has
/// counted ground truth (no box in the size range), as COCOeval.summarize() prints it.
struct CocoBoxAp {
  double ap = -1;         // AP at IoU 0.50:0.95
  double ap50 = -1;       // AP at IoU 0.50
  double ap75 = -1;       // AP at IoU 0.75
  double ap_small = -1;   // area <= 32^2
  double ap_medium = -1;  // 32^2 <= area <= 96^2
  double ap_large = -1;   // area >= 96^2
};

/// Scores `results` against `gt` over every image in `gt.images` (an image without results is
/// one where nothing was found) and every category in `gt.category_ids` (results of other
/// categories are not scored). Throws std::invalid_argument for a result on an image that is not
/// in `gt.images`, as pycocotools refuses such a file.
CocoBoxAp evaluateCocoBoxes(const CocoGroundTruth& gt, const std::vector<CocoResult>& results);

}  // namespace dronebee::experiments
