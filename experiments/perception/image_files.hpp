#pragma once
// Photos on disk for the detector: a folder's image files, each decoded to the RGB buffer
// services::FruitDetector takes (or the reason it cannot be), and the image with its boxes drawn
// for a person to look at. What `dronebee detect` runs on; no simulator involved.
#include <string>
#include <vector>

#include "experiments/perception/coco_json.hpp"
#include "services/fruit_detector.hpp"

namespace dronebee::experiments {

struct ImageFolder {
  /// The files directly in the folder (links followed) named .jpg, .jpeg or .png in any case,
  /// sorted by file name (byte order), as full paths.
  std::vector<std::string> images;
  int other_files = 0;  // files with another name, left out
};

/// Throws std::runtime_error when `folder` is not a readable folder.
ImageFolder listImageFiles(const std::string& folder);

/// `path` decoded as RGB (grey and RGBA become RGB), in its stored pixel grid (an EXIF orientation
/// is not applied: COCO's width, height and boxes count the stored pixels). Throws
/// std::runtime_error saying why it cannot be read: an empty file, not an image OpenCV decodes, or
/// a JPEG or PNG cut short (OpenCV returns a JPEG cut short part-grey, with a warning at most).
services::Image readRgbImage(const std::string& path);

/// Writes `rgb` with `detections` (box and confidence, yellow) and, when given, the ground truth
/// `truth` (thinner, blue) drawn, as the file `path` names (JPEG or PNG by its extension).
/// Throws std::runtime_error when it cannot be written.
void writeDetectionsImage(const std::string& path, const services::Image& rgb,
                          const std::vector<services::FruitDetection>& detections,
                          const std::vector<CocoBox>& truth = {});

}  // namespace dronebee::experiments
