#include "experiments/perception/image_files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace dronebee::experiments {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool isImageName(const fs::path& p) {
  const std::string ext = lower(p.extension().string());
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png";
}

std::vector<std::uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool isJpeg(const std::vector<std::uint8_t>& b) {
  return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}

bool isPng(const std::vector<std::uint8_t>& b) {
  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  return b.size() >= 8 && std::equal(kSignature, kSignature + 8, b.begin());
}

/// Whether a JPEG's segments run to its end-of-image marker. libjpeg decodes a file cut short
/// as far as it goes, fills the rest with grey and only warns, so OpenCV returns a picture: the
/// marker walk is what tells. Segment lengths are followed, so a thumbnail's end marker inside
/// the EXIF segment is not taken for the image's; after each scan header the entropy-coded data
/// runs to the next marker that is neither a stuffed 0xFF00 nor a restart (progressive files
/// hold several scans).
bool jpegComplete(const std::vector<std::uint8_t>& b) {
  const std::size_t n = b.size();
  std::size_t i = 2;
  while (i + 1 < n) {
    if (b[i] != 0xFF) {  // stray bytes between segments: libjpeg skips them, so do we
      ++i;
      continue;
    }
    const std::uint8_t marker = b[i + 1];
    if (marker == 0xFF) {  // fill byte before a marker
      ++i;
      continue;
    }
    i += 2;
    if (marker == 0xD9) return true;                                     // end of image
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (i + 2 > n) return false;
    const std::size_t length = (static_cast<std::size_t>(b[i]) << 8) | b[i + 1];
    if (length < 2) return false;
    i += length;
    if (marker == 0xDA) {  // start of scan: skip its data
      while (i + 1 < n && !(b[i] == 0xFF && b[i + 1] != 0x00 && !(b[i + 1] >= 0xD0 && b[i + 1] <= 0xD7))) ++i;
    }
  }
  return false;
}

/// Whether a PNG holds its closing IEND chunk (trailing bytes after it are allowed, as decoders
/// allow them). OpenCV refuses a PNG cut short too, but libpng says only "Read Error".
bool pngComplete(const std::vector<std::uint8_t>& b) {
  static const std::uint8_t kIend[4] = {'I', 'E', 'N', 'D'};
  return std::search(b.begin() + 8, b.end(), kIend, kIend + 4) != b.end();
}

}  // namespace

ImageFolder listImageFiles(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw std::runtime_error(folder + ": not a folder");
  ImageFolder out;
  fs::directory_iterator it(folder, ec);
  if (ec) throw std::runtime_error(folder + ": cannot list: " + ec.message());
  for (const fs::directory_entry& e : it) {
    if (!e.is_regular_file(ec)) continue;  // folders, broken links
    if (isImageName(e.path())) {
      out.images.push_back(e.path().string());
    } else {
      ++out.other_files;
    }
  }
  std::sort(out.images.begin(), out.images.end());  // one folder: the order of the file names
  return out;
}

services::Image readRgbImage(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readBytes(path);
  if (bytes.empty()) throw std::runtime_error("empty file");
  if (isJpeg(bytes) && !jpegComplete(bytes)) throw std::runtime_error("JPEG cut short (no end-of-image marker)");
  if (isPng(bytes) && !pngComplete(bytes)) throw std::runtime_error("PNG cut short (no IEND chunk)");
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(bytes, cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception& e) {  // a header OpenCV refuses (dimensions too large, ...)
    throw std::runtime_error(std::string("cannot decode (") + e.what() + ")");
  }
  if (bgr.empty()) throw std::runtime_error(isJpeg(bytes) || isPng(bytes) ? "cannot decode" : "not an image");
  services::Image rgb;
  rgb.width = bgr.cols;
  rgb.height = bgr.rows;
  rgb.channels = 3;
  rgb.data.resize(static_cast<std::size_t>(bgr.cols) * bgr.rows * 3);
  cv::Mat view(bgr.rows, bgr.cols, CV_8UC3, rgb.data.data());
  cv::cvtColor(bgr, view, cv::COLOR_BGR2RGB);
  return rgb;
}

void writeDetectionsImage(const std::string& path, const services::Image& rgb,
                          const std::vector<services::FruitDetection>& detections, const std::vector<CocoBox>& truth) {
  const cv::Mat view(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data.data()));
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  // Lines and text grow with the image, so a 4000-px photo shows them as a 640-px one does.
  const int thick = std::max(1, static_cast<int>(std::lround(std::min(rgb.width, rgb.height) / 400.0)));
  const cv::Scalar truth_colour(255, 160, 0), detection_colour(0, 230, 255);  // BGR: blue, yellow
  const double text_scale = 0.35 * thick;
  const int text_thick = std::max(1, thick / 2);
  for (const services::FruitDetection& d : detections) {
    cv::rectangle(bgr, cv::Point(d.x_min, d.y_min), cv::Point(d.x_max, d.y_max), detection_colour, thick);
    char label[16];
    std::snprintf(label, sizeof label, "%.2f", d.confidence);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, text_scale, text_thick, &baseline);
    // Above the box, or inside it at the top edge of the image.
    const int y = d.y_min - 3 >= size.height ? d.y_min - 3 : d.y_min + size.height + 3;
    cv::putText(bgr, label, cv::Point(d.x_min, y), cv::FONT_HERSHEY_SIMPLEX, text_scale, detection_colour, text_thick);
  }
  // The ground truth last and thinner, so that a box found exactly still shows both.
  for (const CocoBox& g : truth) {
    cv::rectangle(bgr, cv::Point2d(g.x, g.y), cv::Point2d(g.x + g.w - 1, g.y + g.h - 1), truth_colour, text_thick);
  }
  bool written = false;
  try {
    written = cv::imwrite(path, bgr);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot write (" + e.what() + ")");
  }
  if (!written) throw std::runtime_error(path + ": cannot write");
}

}  // namespace dronebee::experiments
