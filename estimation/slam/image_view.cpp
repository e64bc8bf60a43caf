#include "estimation/slam/image_view.hpp"

#include <stdexcept>
#include <string>

namespace dronebee::estimation::slam {

ImageView viewOf(const services::Image& image) {
  if (image.channels != 1)
    throw std::invalid_argument("image has " + std::to_string(image.channels) + " channels, expected 1 (grey)");
  if (image.width < 0 || image.height < 0 ||
      image.data.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw std::invalid_argument("image buffer holds " + std::to_string(image.data.size()) + " bytes, expected " +
                                std::to_string(image.width) + "x" + std::to_string(image.height));
  return ImageView{image.data.empty() ? nullptr : image.data.data(), image.width, image.height, image.width};
}

void requireSize(const ImageView& image, int width, int height, const char* what) {
  if (image.empty()) throw std::invalid_argument(std::string(what) + ": empty image");
  if (image.width != width || image.height != height)
    throw std::invalid_argument(std::string(what) + ": image is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + ", expected " + std::to_string(width) + "x" +
                                std::to_string(height));
  if (image.stride < image.width) throw std::invalid_argument(std::string(what) + ": row stride below the width");
}

}  // namespace dronebee::estimation::slam
