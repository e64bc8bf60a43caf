#pragma once
// COCO's JSON, the parts box AP needs: an instances file (images, annotations, categories) and a
// results list ([{image_id, category_id, bbox, score}, ...]), read as pycocotools reads them, so
// that `dronebee detect --coco` scores the files any COCO tool scores. Unknown fields are ignored.
#include <cstdint>
#include <string>
#include <vector>

namespace dronebee::experiments {

/// COCO's box: [x, y, w, h] in pixels, (x, y) the top-left corner and w, h the extent, so the
/// box over pixels 0..9 is [0, 0, 10, 10] (services::FruitDetection's inclusive bounds + 1).
struct CocoBox {
  double x = 0, y = 0, w = 0, h = 0;
};

struct CocoImage {
  std::int64_t id = 0;
  std::string file_name;
  int width = 0, height = 0;  // 0 when the file does not say
};

struct CocoAnnotation {
  std::int64_t id = 0;
  std::int64_t image_id = 0;
  std::int64_t category_id = 0;
  CocoBox bbox;
  /// The file's `area`, which COCO's size ranges use (for a box from a mask it is the mask's,
  /// smaller than w * h); w * h where the file has none.
  double area = 0;
  bool iscrowd = false;  // absent: false
};

struct CocoGroundTruth {
  std::vector<CocoImage> images;
  std::vector<CocoAnnotation> annotations;
  /// The ids in `categories` (what pycocotools evaluates); where the file lists none, those the
  /// annotations use.
  std::vector<std::int64_t> category_ids;
};

struct CocoResult {
  std::int64_t image_id = 0;
  std::int64_t category_id = 1;
  CocoBox bbox;
  double score = 0;
  std::string file_name;  // written when set, so a person can find the image; scorers ignore it
};

/// An instances file. Throws std::runtime_error naming the file and the field at fault
/// ("gt.json: annotations[3].bbox: expected 4 numbers"), and for two images with one id.
CocoGroundTruth readCocoGroundTruth(const std::string& path);
/// The same from text; `source` names it in errors.
CocoGroundTruth parseCocoGroundTruth(const std::string& text, const std::string& source);

/// A results list. Throws std::runtime_error naming the file and the entry at fault.
std::vector<CocoResult> readCocoResults(const std::string& path);
std::vector<CocoResult> parseCocoResults(const std::string& text, const std::string& source);

/// `results` as a COCO results list, one entry a line; numbers in the shortest form that reads
/// back to the same double.
std::string cocoResultsJson(const std::vector<CocoResult>& results);

}  // namespace dronebee::experiments
