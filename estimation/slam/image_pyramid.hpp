#pragma once
// The image pyramid of one camera: level 0 is a copy of the image, level l is level l-1 resized
// by 1 / scale (bilinear, pixel centres aligned as cv::resize aligns them), plus a Gaussian-blurred
// copy of every level (7 taps, sigma 2) for the descriptors. All buffers and interpolation tables
// are allocated once, for one image size; build() only writes into them. The resize and blur are
// our own fixed-point loops rather than OpenCV's because those allocate scratch on every call.
#include <cstdint>
#include <vector>

#include "estimation/slam/image_view.hpp"
#include "estimation/slam/slam_params.hpp"

namespace dronebee::estimation::slam {

class ImagePyramid {
 public:
  /// Throws std::invalid_argument for bad params or a size too small for `levels` levels.
  ImagePyramid(const PyramidParams& params, int width, int height);

  /// Throws std::invalid_argument for an empty image or one of another size.
  void build(const ImageView& image);

  int levels() const { return static_cast<int>(levels_.size()); }
  int width(int level) const { return levels_[static_cast<std::size_t>(level)].width; }
  int height(int level) const { return levels_[static_cast<std::size_t>(level)].height; }
  ImageView level(int l) const { return view(levels_[static_cast<std::size_t>(l)], false); }
  ImageView blurred(int l) const { return view(levels_[static_cast<std::size_t>(l)], true); }
  /// Level-0 pixels per level pixel along x and y (width(0) / width(l): about scale^l).
  double scaleX(int l) const { return levels_[static_cast<std::size_t>(l)].sx; }
  double scaleY(int l) const { return levels_[static_cast<std::size_t>(l)].sy; }
  /// Level-0 coordinates of the centre of level pixel (x, y) (pixel centres line up as resizing
  /// maps them: x0 + 0.5 = (x + 0.5) sx).
  double toLevel0X(int l, double x) const { return (x + 0.5) * scaleX(l) - 0.5; }
  double toLevel0Y(int l, double y) const { return (y + 0.5) * scaleY(l) - 0.5; }

 private:
  struct Level {
    int width = 0, height = 0;
    double sx = 1, sy = 1;
    std::vector<std::uint8_t> image, blurred;
    // Bilinear taps from the level above: source index and weight (of 128) of the second tap.
    std::vector<int> x0, y0;
    std::vector<int> wx, wy;
  };
  void resizeInto(const Level& from, Level& to);
  void blur(Level& level);
  static ImageView view(const Level& l, bool blurred) {
    return ImageView{blurred ? l.blurred.data() : l.image.data(), l.width, l.height, l.width};
  }
  std::vector<Level> levels_;
  std::vector<int> row_scratch_;             // one blended row (resize)
  std::vector<std::uint8_t> pad_scratch_;    // one row with its reflected border (blur)
  std::vector<std::uint16_t> blur_scratch_;  // the horizontal pass of the blur
};

}  // namespace dronebee::estimation::slam
