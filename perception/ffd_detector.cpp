#include "perception/ffd_detector.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <c10/core/InferenceMode.h>
#include <torch/csrc/jit/api/module.h>
#include <torch/csrc/jit/serialization/import.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/ffd_geometry.hpp"

namespace dronebee::perception {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSidecarFormat = "dronebee-ffd-1";

/// What the model's output was instead of (scores, boxes); its message names the file already.
class WrongOutput : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One line for a user: c10::Error's what() carries a C++ backtrace, the TorchScript interpreter's
// a script traceback whose last line is the cause.
std::string errorText(const std::exception& e) {
  const auto* c10 = dynamic_cast<const c10::Error*>(&e);
  const std::string text = c10 ? c10->what_without_backtrace() : e.what();
  const std::string first = text.substr(0, text.find('\n'));
  std::string last = text.substr(0, text.find_last_not_of("\n ") + 1);
  last = last.substr(last.find_last_of('\n') + 1);
  return last.empty() || last == first ? first : first + " ... " + last;
}

void requireImage(const services::Image& rgb) {
  const std::string got = std::to_string(rgb.width) + "x" + std::to_string(rgb.height) + "x" +
                          std::to_string(rgb.channels) + " with " + std::to_string(rgb.data.size()) + " bytes";
  if (rgb.width <= 0 || rgb.height <= 0 || rgb.data.empty())
    throw std::invalid_argument("FfdDetector::detect: empty image (" + got + ")");
  if (rgb.channels != 3)
    throw std::invalid_argument("FfdDetector::detect: expected an RGB image (3 channels), got " + got);
  if (rgb.data.size() != static_cast<std::size_t>(rgb.width) * rgb.height * 3)
    throw std::invalid_argument("FfdDetector::detect: the buffer does not match the size: " + got + ", expected " +
                                std::to_string(static_cast<std::size_t>(rgb.width) * rgb.height * 3) + " bytes");
}

/// (scores [N], boxes [N, 4]) as contiguous float tensors, or an error saying what came instead.
std::pair<at::Tensor, at::Tensor> modelOutputs(const c10::IValue& out, const std::string& model) {
  const auto wrong = [&](const std::string& what) {
    return WrongOutput(model + ": not an FFD model: forward() must return (scores [1, N], boxes [1, N, 4]), " + what);
  };
  if (!out.isTuple()) throw wrong("got a " + out.tagKind());
  const auto& elems = out.toTupleRef().elements();
  if (elems.size() != 2) throw wrong("got a tuple of " + std::to_string(elems.size()));
  if (!elems[0].isTensor() || !elems[1].isTensor()) throw wrong("got a tuple that is not of two tensors");
  const at::Tensor scores = elems[0].toTensor();
  const at::Tensor boxes = elems[1].toTensor();
  const auto shape = [](const at::Tensor& t) {
    std::string s = "[";
    for (std::int64_t i = 0; i < t.dim(); ++i) s += (i ? ", " : "") + std::to_string(t.size(i));
    return s + "]";
  };
  if (scores.dim() != 2 || scores.size(0) != 1 || boxes.dim() != 3 || boxes.size(0) != 1 || boxes.size(2) != 4 ||
      boxes.size(1) != scores.size(1)) {
    throw wrong("got " + shape(scores) + " and " + shape(boxes));
  }
  if (scores.scalar_type() != at::kFloat || boxes.scalar_type() != at::kFloat) throw wrong("not of float32");
  return {scores[0].contiguous(), boxes[0].contiguous()};
}

}  // namespace

FfdSidecar loadFfdSidecar(const std::string& model_path) {
  const std::string path = fs::path(model_path).replace_extension(".json").string();
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot read the sidecar of " + model_path +
                             " (it says how the model is fed: {\"format\": \"" + kSidecarFormat +
                             "\", \"input_size\", \"multiple\", \"pad_value\", \"score_threshold\"})");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
  const auto fail = [&](const std::string& what) { return std::runtime_error(path + ": " + what); };
  if (!j.is_object()) throw fail("expected an object");
  const auto number = [&](const char* key, double lo, double hi, bool whole) {
    if (!j.contains(key)) throw fail(std::string("missing \"") + key + "\"");
    const nlohmann::json& v = j[key];
    if (!v.is_number() || (whole && !v.is_number_integer()))
      throw fail(std::string("\"") + key + "\" must be " + (whole ? "a whole number" : "a number"));
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi))
      throw fail(std::string("\"") + key + "\" = " + v.dump() + " is outside [" + nlohmann::json(lo).dump() + ", " +
                 nlohmann::json(hi).dump() + "]");
    return x;
  };
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != kSidecarFormat) {
    throw fail(std::string("\"format\" must be \"") + kSidecarFormat + "\", got " +
               (j.contains("format") ? j["format"].dump() : std::string("none")));
  }
  FfdSidecar s;
  s.input_size = static_cast<int>(number("input_size", 32, 4096, true));
  s.multiple = static_cast<int>(number("multiple", 1, 1024, true));
  s.pad_value = number("pad_value", 0.0, 1.0, false);
  s.score_threshold = number("score_threshold", 0.0, 1.0, false);
  return s;
}

struct FfdDetector::Impl {
  std::string model_path;
  torch::jit::Module module;
  FfdSidecar sidecar;
  int threads = 1;
  double min_confidence = 0.3;
  int input_size = 320;
  std::vector<float> input;  // the network's input, reused frame to frame
  cv::Mat resized;

  std::vector<services::FruitDetection> run(const FfdInputGeometry& g, const cv::Mat& rgb) {
    // Intra-op threads are per process and, with OpenMP, per calling thread: set them where the
    // forward pass runs.
    if (at::get_num_threads() != threads) at::set_num_threads(threads);
    const cv::Mat* src = &rgb;
    if (g.resized()) {
      cv::resize(rgb, resized, cv::Size(g.resized_width, g.resized_height), 0, 0,
                 g.enlarged() ? cv::INTER_LINEAR : cv::INTER_AREA);
      src = &resized;
    }
    // uint8 HWC -> float CHW in [0, 1], the padding right and bottom at pad_value.
    const std::size_t plane = static_cast<std::size_t>(g.padded_width) * g.padded_height;
    input.assign(3 * plane, static_cast<float>(sidecar.pad_value));
    for (int y = 0; y < src->rows; ++y) {
      const std::uint8_t* row = src->ptr<std::uint8_t>(y);
      const std::size_t base = static_cast<std::size_t>(y) * g.padded_width;
      for (int x = 0; x < src->cols; ++x) {
        for (int c = 0; c < 3; ++c) input[c * plane + base + x] = static_cast<float>(row[3 * x + c]) / 255.0f;
      }
    }
    c10::InferenceMode guard;
    const at::Tensor x = at::from_blob(input.data(), {1, 3, g.padded_height, g.padded_width}, at::kFloat);
    const auto [scores, boxes] = modelOutputs(module.forward({x}), model_path);
    return ffdDetections(g, scores.data_ptr<float>(), boxes.data_ptr<float>(), static_cast<std::size_t>(scores.size(0)),
                         min_confidence, kMaxDetections);
  }
};

FfdDetector::FfdDetector(const FfdOptions& o) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (o.threads < 1 || o.threads > 256)
    throw std::invalid_argument("FfdDetector: threads must be in [1, 256], got " + std::to_string(o.threads));
  if (o.min_confidence > 1.0 || std::isnan(o.min_confidence))
    throw std::invalid_argument("FfdDetector: min_confidence must be at most 1 (negative: the model's own)");
  if (o.input_size != 0 && (o.input_size < 32 || o.input_size > 4096))
    throw std::invalid_argument("FfdDetector: input_size must be 0 (the model's own) or in [32, 4096], got " +
                                std::to_string(o.input_size));
  m.model_path = o.model;
  if (o.model.empty()) throw std::runtime_error("FfdDetector: no model file given");
  std::error_code ec;
  if (!fs::is_regular_file(o.model, ec)) {
    throw std::runtime_error(o.model + (fs::exists(o.model, ec) ? ": not a model file" : ": no such model file"));
  }
  m.sidecar = loadFfdSidecar(o.model);
  m.threads = o.threads;
  m.min_confidence = o.min_confidence >= 0 ? o.min_confidence : m.sidecar.score_threshold;
  m.input_size = o.input_size > 0 ? o.input_size : m.sidecar.input_size;
  at::set_num_threads(m.threads);
  try {
    torch::jit::Module loaded = torch::jit::load(o.model, c10::Device(c10::kCPU));
    // A frozen module has no "training" attribute left; eval() would assert on it. One that is
    // not frozen yet is frozen by optimize_for_inference, which needs eval mode.
    if (loaded.hasattr("training")) loaded.eval();
    // Folds batch norms into convolutions and fuses what it can (about 5x on this network).
    m.module = torch::jit::optimize_for_inference(loaded);
  } catch (const std::exception& e) {
    throw std::runtime_error(o.model + ": not a TorchScript model libtorch can load: " + errorText(e));
  }
  // The profiling executor specializes the graph on its first runs: run them on the shape of a
  // 4:3 camera frame now, which also checks what forward() returns.
  const cv::Mat blank(std::max(1, m.input_size * 3 / 4), m.input_size, CV_8UC3, cv::Scalar::all(128));
  const FfdInputGeometry g = ffdInputGeometry(blank.cols, blank.rows, m.input_size, m.sidecar.multiple);
  try {
    for (int i = 0; i < 2; ++i) m.run(g, blank);
  } catch (const WrongOutput&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(o.model + ": forward() failed on a blank " + std::to_string(blank.cols) + "x" +
                             std::to_string(blank.rows) + " input: " + errorText(e));
  }
}

FfdDetector::~FfdDetector() = default;

std::vector<services::FruitDetection> FfdDetector::detect(const services::Image& rgb) {
  requireImage(rgb);
  Impl& m = *impl_;
  const FfdInputGeometry g = ffdInputGeometry(rgb.width, rgb.height, m.input_size, m.sidecar.multiple);
  // cv::Mat only reads through this header: the buffer stays the caller's.
  const cv::Mat image(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data.data()));
  try {
    return m.run(g, image);
  } catch (const WrongOutput&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(m.model_path + ": forward() failed on a " + std::to_string(rgb.width) + "x" +
                             std::to_string(rgb.height) + " image: " + errorText(e));
  }
}

double FfdDetector::minConfidence() const {
  return impl_->min_confidence;
}
int FfdDetector::inputSize() const {
  return impl_->input_size;
}

}  // namespace dronebee::perception
