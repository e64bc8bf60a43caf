#pragma once
// A non-owning view of an 8-bit grey image (data, size, row stride in bytes): what the SLAM's
// public headers pass around instead of cv::Mat, so that including them does not pull OpenCV in.
#include <cstddef>
#include <cstdint>

#include "services/sensor_data.hpp"

namespace dronebee::estimation::slam {

struct ImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;  // bytes from one row to the next (>= width)

  bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
  const std::uint8_t* row(int y) const { return data + y * stride; }
  std::uint8_t at(int x, int y) const { return data[y * stride + x]; }
};

/// A view of a grey services::Image; throws std::invalid_argument for a colour image or one whose
/// buffer does not hold width x height bytes.
ImageView viewOf(const services::Image& image);

/// Throws std::invalid_argument("WHAT: empty image" / "WHAT: image is WxH, expected WxH") unless
/// `image` is non-empty and `width` x `height`.
void requireSize(const ImageView& image, int width, int height, const char* what);

}  // namespace dronebee::estimation::slam
