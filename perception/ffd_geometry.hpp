#pragma once
// The geometry around the learned FFD detector, apart from the network so that it can be tested
// without libtorch: how an image is scaled and padded into the network's input, and how the
// network's boxes (continuous input pixels) come back as services::FruitDetection (inclusive
// pixel indices of the original image). It must match what the model was trained on exactly
// (training/ffd): the longer side is scaled to the input size, the rest padded right and bottom.
#include <cstddef>
#include <vector>

#include "services/fruit_detector.hpp"

namespace dronebee::perception {

/// An image of `width` x `height` as the network sees it.
struct FfdInputGeometry {
  int width = 0, height = 0;                  // the original image, px
  int resized_width = 0, resized_height = 0;  // after scaling, px (the longer side = input size)
  int padded_width = 0, padded_height = 0;    // after padding to the next multiple, px
  /// resized / original per axis: the rounding of the shorter side makes the two differ by less
  /// than half a pixel, and boxes are mapped back by the scale the resize really applied.
  double scale_x = 1.0, scale_y = 1.0;
  bool resized() const { return resized_width != width || resized_height != height; }
  bool enlarged() const { return resized_width > width || resized_height > height; }
};

/// Throws std::invalid_argument for a non-positive size, input size or multiple.
FfdInputGeometry ffdInputGeometry(int width, int height, int input_size, int multiple);

/// One network output: box x1, y1, x2, y2 in continuous input pixels (the input spans
/// [0, padded_width] x [0, padded_height]) and its score.
struct FfdRawBox {
  float x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  float score = 0;
};

/// The box in the original image: divided by the scale, clipped to the image, bounds as inclusive
/// pixel indices (x_min = floor(x1), x_max = ceil(x2) - 1), at least one pixel wide and high;
/// the circle is the clipped box's centre (in FruitDetection's convention: pixel centres at
/// integers) and half its longer side.
services::FruitDetection ffdDetection(const FfdInputGeometry& g, const FfdRawBox& box);

/// The detections of one forward pass: `scores` [n] and `boxes` [n x 4] as the network returns
/// them; those with a finite score >= `min_confidence` and a finite box, best first (ties in
/// query order), at most `max_detections`.
std::vector<services::FruitDetection> ffdDetections(const FfdInputGeometry& g, const float* scores, const float* boxes,
                                                    std::size_t n, double min_confidence, std::size_t max_detections);

}  // namespace dronebee::perception
