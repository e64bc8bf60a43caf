// The learned FFD detector's C++ side: the input geometry on its own, the wiring of image ->
// network input -> detections on test-made TorchScript modules, the errors a user can cause (bad
// images, missing or wrong model files and sidecars), and the committed model's outputs on a
// committed frame (skipped until the trained model and its expected outputs are committed).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/detector_factory.hpp"
#include "perception/ffd_detector.hpp"
#include "perception/ffd_geometry.hpp"
#include "tests/perception/ffd_test_models.hpp"

namespace dronebee::perception {
namespace {

namespace fs = std::filesystem;
using services::FruitDetection;
using services::Image;

// ---- geometry -------------------------------------------------------------------------------

TEST(FfdGeometry, CameraFrameAtTheInputSizeIsOnlyPadded) {
  const FfdInputGeometry g = ffdInputGeometry(320, 240, 320, 32);
  EXPECT_FALSE(g.resized());
  EXPECT_EQ(g.resized_width, 320);
  EXPECT_EQ(g.resized_height, 240);
  EXPECT_EQ(g.padded_width, 320);
  EXPECT_EQ(g.padded_height, 256);
  EXPECT_DOUBLE_EQ(g.scale_x, 1.0);
  EXPECT_DOUBLE_EQ(g.scale_y, 1.0);
}

TEST(FfdGeometry, LongerSideIsScaledToTheInputSize) {
  const FfdInputGeometry shrink = ffdInputGeometry(640, 480, 320, 32);
  EXPECT_TRUE(shrink.resized());
  EXPECT_FALSE(shrink.enlarged());
  EXPECT_EQ(shrink.resized_width, 320);
  EXPECT_EQ(shrink.resized_height, 240);
  EXPECT_DOUBLE_EQ(shrink.scale_x, 0.5);

  const FfdInputGeometry enlarge = ffdInputGeometry(160, 120, 320, 32);
  EXPECT_TRUE(enlarge.enlarged());
  EXPECT_EQ(enlarge.resized_width, 320);
  EXPECT_EQ(enlarge.resized_height, 240);
  EXPECT_DOUBLE_EQ(enlarge.scale_y, 2.0);

  const FfdInputGeometry portrait = ffdInputGeometry(240, 320, 320, 32);
  EXPECT_FALSE(portrait.resized());
  EXPECT_EQ(portrait.padded_width, 256);
  EXPECT_EQ(portrait.padded_height, 320);
}

TEST(FfdGeometry, ShorterSideIsRoundedAndEachAxisKeepsItsOwnScale) {
  // 100 * 320 / 333 = 96.1: 96 rows, and boxes map back by 96 / 100, not by 320 / 333.
  const FfdInputGeometry g = ffdInputGeometry(333, 100, 320, 32);
  EXPECT_EQ(g.resized_width, 320);
  EXPECT_EQ(g.resized_height, 96);
  EXPECT_EQ(g.padded_width, 320);
  EXPECT_EQ(g.padded_height, 96);
  EXPECT_DOUBLE_EQ(g.scale_x, 320.0 / 333.0);
  EXPECT_DOUBLE_EQ(g.scale_y, 0.96);
  // A sliver never rounds to nothing.
  EXPECT_EQ(ffdInputGeometry(1000, 1, 320, 32).resized_height, 1);
  EXPECT_EQ(ffdInputGeometry(1000, 1, 320, 32).padded_height, 32);
}

TEST(FfdGeometry, RejectsNonPositiveSizes) {
  EXPECT_THROW(ffdInputGeometry(0, 240, 320, 32), std::invalid_argument);
  EXPECT_THROW(ffdInputGeometry(320, 240, 0, 32), std::invalid_argument);
  EXPECT_THROW(ffdInputGeometry(320, 240, 320, 0), std::invalid_argument);
}

TEST(FfdGeometry, BoxComesBackInOriginalPixelsWithInclusiveBounds) {
  const FfdInputGeometry g = ffdInputGeometry(640, 480, 320, 32);
  const FruitDetection d = ffdDetection(g, {10.2f, 20.0f, 50.5f, 60.0f, 0.8f});
  // x 20.4 .. 101, y 40 .. 120 in the original: pixel 20 is partly in, pixel 101 is not.
  EXPECT_EQ(d.x_min, 20);
  EXPECT_EQ(d.x_max, 100);
  EXPECT_EQ(d.y_min, 40);
  EXPECT_EQ(d.y_max, 119);
  EXPECT_FLOAT_EQ(static_cast<float>(d.confidence), 0.8f);
  EXPECT_NEAR(d.center_x, 0.5 * (20.4 + 101.0) - 0.5, 1e-4);
  EXPECT_NEAR(d.center_y, 79.5, 1e-4);
  EXPECT_NEAR(d.radius_px, 0.5 * (101.0 - 20.4), 1e-4);
}

TEST(FfdGeometry, BoxIsClippedToTheImageAndKeepsOnePixel) {
  const FfdInputGeometry g = ffdInputGeometry(320, 240, 320, 32);
  const FruitDetection over = ffdDetection(g, {-12.0f, 230.0f, 330.0f, 256.0f, 0.5f});  // into the padding
  EXPECT_EQ(over.x_min, 0);
  EXPECT_EQ(over.x_max, 319);
  EXPECT_EQ(over.y_min, 230);
  EXPECT_EQ(over.y_max, 239);
  EXPECT_NEAR(over.radius_px, 160.0, 1e-4);  // the clipped box's longer side
  const FruitDetection in_padding = ffdDetection(g, {40.0f, 244.0f, 56.0f, 252.0f, 0.5f});
  EXPECT_EQ(in_padding.y_min, 239);
  EXPECT_EQ(in_padding.y_max, 239);
  const FruitDetection sliver = ffdDetection(g, {10.2f, 5.0f, 10.4f, 5.0f, 0.5f});
  EXPECT_EQ(sliver.width(), 1);
  EXPECT_EQ(sliver.height(), 1);
}

TEST(FfdGeometry, DetectionsAreThresholdedSortedAndCapped) {
  const FfdInputGeometry g = ffdInputGeometry(320, 240, 320, 32);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> scores = {0.2f, 0.9f, 0.5f, nan, 0.95f, 0.5f, 0.3f};
  std::vector<float> boxes;
  for (int i = 0; i < 7; ++i) {
    const float x = 10.0f * i;
    boxes.insert(boxes.end(), {x, 0.0f, x + 5.0f, 5.0f});
  }
  boxes[4 * 4 + 2] = inf;  // the best score, but no box
  const auto all = ffdDetections(g, scores.data(), boxes.data(), scores.size(), 0.3, 100);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].x_min, 10);  // 0.9
  EXPECT_EQ(all[1].x_min, 20);  // 0.5, earlier query first
  EXPECT_EQ(all[2].x_min, 50);  // 0.5
  EXPECT_EQ(all[3].x_min, 60);  // 0.3: the threshold itself is kept
  const auto capped = ffdDetections(g, scores.data(), boxes.data(), scores.size(), 0.3, 2);
  ASSERT_EQ(capped.size(), 2u);
  EXPECT_EQ(capped[1].x_min, 20);
}

// ---- the detector on test-made models ---------------------------------------------------------

class FfdModelFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("ffd_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string writeSidecar(const std::string& model, const std::string& text) const {
    const std::string p = fs::path(model).replace_extension(".json").string();
    std::ofstream(p) << text;
    return p;
  }
  std::string sidecar(double pad_value = 0.25, double threshold = 0.3, int input_size = 320) const {
    return "{\"format\": \"dronebee-ffd-1\", \"input_size\": " + std::to_string(input_size) +
           ", \"multiple\": 32, \"pad_value\": " + std::to_string(pad_value) +
           ", \"score_threshold\": " + std::to_string(threshold) + "}";
  }
  /// The cell-red look-alike with its sidecar.
  std::string cellRedModel(double pad_value = 0.25, double threshold = 0.3) const {
    const std::string p = path("cell_red.pt");
    testing::writeScriptedModel(p, testing::cellRedForward());
    writeSidecar(p, sidecar(pad_value, threshold));
    return p;
  }
  /// The message of the std::runtime_error `make` throws ("" if it throws none).
  template <typename F>
  static std::string runtimeError(F make) {
    try {
      make();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

Image rgbImage(int width, int height, std::uint8_t r = 0, std::uint8_t g = 0, std::uint8_t b = 0) {
  Image im;
  im.width = width;
  im.height = height;
  im.channels = 3;
  im.data.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0; i < im.data.size(); i += 3) im.data[i] = r, im.data[i + 1] = g, im.data[i + 2] = b;
  return im;
}

void paint(Image& im, int x0, int y0, int x1, int y1, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = &im.data[(static_cast<std::size_t>(y) * im.width + x) * 3];
      p[0] = r, p[1] = g, p[2] = b;
    }
  }
}

TEST_F(FfdModelFiles, ImageIsScaledFedAsRgbAndBoxesMappedBack) {
  FfdDetector det({cellRedModel(), 1, -1.0, 0});
  EXPECT_EQ(det.name(), "ffd");
  EXPECT_DOUBLE_EQ(det.minConfidence(), 0.3);
  EXPECT_EQ(det.inputSize(), 320);
  // A red square on a green image twice the input size: halved, it fills the 16 px cells (2..3, 3..4).
  Image im = rgbImage(640, 480, 0, 200, 0);
  paint(im, 64, 96, 128, 160, 255, 0, 0);
  const auto dets = det.detect(im);
  ASSERT_EQ(dets.size(), 4u);
  const int expect[4][2] = {{64, 96}, {96, 96}, {64, 128}, {96, 128}};  // row-major: ties keep query order
  for (std::size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(dets[i].x_min, expect[i][0]);
    EXPECT_EQ(dets[i].y_min, expect[i][1]);
    EXPECT_EQ(dets[i].x_max, expect[i][0] + 31);
    EXPECT_EQ(dets[i].y_max, expect[i][1] + 31);
    EXPECT_FLOAT_EQ(static_cast<float>(dets[i].confidence), 1.0f);
    EXPECT_NEAR(dets[i].radius_px, 16.0, 1e-6);
  }
  // The same scene at the input size gives the same cells, unscaled (no resize).
  Image small = rgbImage(320, 240, 0, 200, 0);
  paint(small, 32, 48, 64, 80, 255, 0, 0);
  const auto same = det.detect(small);
  ASSERT_EQ(same.size(), 4u);
  EXPECT_EQ(same[0].x_min, 32);
  EXPECT_EQ(same[3].y_max, 79);
  // Blue instead of red: channel 0 is red, so nothing.
  Image blue = rgbImage(320, 240, 0, 0, 255);
  EXPECT_TRUE(det.detect(blue).empty());
}

TEST_F(FfdModelFiles, ShrinkingAveragesAsTrainingDid) {
  // Every third column red at three times the input size: INTER_AREA averages each 3 x 3 block to
  // 85 of 255, where a sampling resize (INTER_LINEAR at a 3x reduction) would keep the red column.
  FfdDetector det({cellRedModel(), 1, 0.2, 0});
  Image im = rgbImage(960, 720);
  for (int x = 1; x < 960; x += 3) paint(im, x, 0, x + 1, 720, 255, 0, 0);
  const auto dets = det.detect(im);
  ASSERT_EQ(dets.size(), FfdDetector::kMaxDetections);  // 300 cells qualify, the best 100 are kept
  EXPECT_NEAR(dets.front().confidence, 85.0 / 255.0, 1e-6);
  EXPECT_NEAR(dets.back().confidence, 85.0 / 255.0, 1e-6);
  EXPECT_EQ(dets.front().x_min, 0);
  EXPECT_EQ(dets.front().x_max, 47);  // a 16 px cell, three times as wide in the original
}

TEST_F(FfdModelFiles, PaddingIsBelowTheImageAtThePadValue) {
  // A black frame: only the 16 padding rows (240..255) carry red, at pad_value 0.5.
  FfdDetector det({cellRedModel(0.5, 0.4), 1, -1.0, 0});
  const auto dets = det.detect(rgbImage(320, 240));
  ASSERT_EQ(dets.size(), 20u);  // one row of 320 / 16 cells
  for (const FruitDetection& d : dets) {
    EXPECT_EQ(d.y_min, 239);  // clipped to the last row of the image
    EXPECT_EQ(d.y_max, 239);
    EXPECT_NEAR(d.confidence, 0.5, 1e-6);
  }
  // The option overrides the sidecar's threshold.
  FfdDetector strict({path("cell_red.pt"), 1, 0.6, 0});
  EXPECT_TRUE(strict.detect(rgbImage(320, 240)).empty());
}

TEST_F(FfdModelFiles, BadImagesAreRefusedClearly) {
  FfdDetector det({cellRedModel(), 1, -1.0, 0});
  const auto message = [&](const Image& im) {
    try {
      det.detect(im);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no std::invalid_argument");
  };
  EXPECT_NE(message(Image{}).find("empty image"), std::string::npos);
  Image gray = rgbImage(32, 32);
  gray.channels = 1;
  gray.data.resize(32 * 32);
  EXPECT_NE(message(gray).find("3 channels"), std::string::npos) << message(gray);
  Image short_buffer = rgbImage(32, 32);
  short_buffer.data.pop_back();
  EXPECT_NE(message(short_buffer).find("does not match"), std::string::npos) << message(short_buffer);
}

TEST_F(FfdModelFiles, MissingModelOrSidecarNamesTheFile) {
  const std::string missing = path("nowhere.pt");
  EXPECT_EQ(runtimeError([&] { FfdDetector({missing}); }), missing + ": no such model file");
  EXPECT_EQ(runtimeError([&] { FfdDetector({dir_.string()}); }), dir_.string() + ": not a model file");
  const std::string no_sidecar = path("no_sidecar.pt");
  testing::writeScriptedModel(no_sidecar, testing::cellRedForward());
  EXPECT_NE(runtimeError([&] { FfdDetector({no_sidecar}); }).find(path("no_sidecar.json")), std::string::npos);
}

TEST_F(FfdModelFiles, WrongSidecarNamesTheFileAndTheKey) {
  const std::string model = path("m.pt");
  testing::writeScriptedModel(model, testing::cellRedForward());
  const auto err = [&](const std::string& text) {
    writeSidecar(model, text);
    return runtimeError([&] { FfdDetector({model}); });
  };
  const std::string json = path("m.json");
  EXPECT_NE(err("not json").find(json + ": not JSON"), std::string::npos);
  EXPECT_NE(err("{\"format\": \"yolo\"}").find("\"format\" must be \"dronebee-ffd-1\""), std::string::npos);
  EXPECT_NE(err("{\"format\": \"dronebee-ffd-1\", \"multiple\": 32, \"pad_value\": 0.5, \"score_threshold\": 0.3}")
                .find("missing \"input_size\""),
            std::string::npos);
  EXPECT_NE(err("{\"format\": \"dronebee-ffd-1\", \"input_size\": 320.5, \"multiple\": 32, \"pad_value\": 0.5, "
                "\"score_threshold\": 0.3}")
                .find("\"input_size\" must be a whole number"),
            std::string::npos);
  EXPECT_NE(err("{\"format\": \"dronebee-ffd-1\", \"input_size\": 320, \"multiple\": 32, \"pad_value\": 0.5, "
                "\"score_threshold\": 1.5}")
                .find("\"score_threshold\" = 1.5 is outside [0"),
            std::string::npos);
}

TEST_F(FfdModelFiles, GarbageOrTruncatedModelNamesTheFile) {
  const std::string text = path("text.pt");
  std::ofstream(text) << "this is not a TorchScript archive\n";
  writeSidecar(text, sidecar());
  const std::string text_error = runtimeError([&] { FfdDetector({text}); });
  EXPECT_EQ(text_error.rfind(text + ": not a TorchScript model", 0), 0u) << text_error;
  EXPECT_EQ(text_error.find('\n'), std::string::npos) << "no backtrace in a user's error: " << text_error;

  const std::string whole = path("whole.pt");
  testing::writeScriptedModel(whole, testing::cellRedForward());
  std::string bytes;
  {
    std::ifstream in(whole, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string truncated = path("truncated.pt");
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  writeSidecar(truncated, sidecar());
  EXPECT_EQ(runtimeError([&] { FfdDetector({truncated}); }).rfind(truncated + ": not a TorchScript model", 0), 0u);
}

TEST_F(FfdModelFiles, ModelThatDoesNotReturnScoresAndBoxesNamesTheFile) {
  const auto err = [&](const std::string& name, const std::string& forward) {
    const std::string p = path(name);
    testing::writeScriptedModel(p, forward);
    writeSidecar(p, sidecar());
    return runtimeError([&] { FfdDetector({p}); });
  };
  const std::string tensor = err("tensor.pt", "def forward(self, x):\n    return x\n");
  EXPECT_EQ(tensor.rfind(path("tensor.pt") + ": not an FFD model", 0), 0u) << tensor;
  const std::string shapes = err("shapes.pt", "def forward(self, x):\n    return x, x\n");
  EXPECT_NE(shapes.find("got [1, 3, 256, 320] and [1, 3, 256, 320]"), std::string::npos) << shapes;
  const std::string three = err("three.pt", "def forward(self, x):\n    return x, x, x\n");
  EXPECT_NE(three.find("a tuple of 3"), std::string::npos) << three;
  // Fails inside forward(): still one line naming the file.
  const std::string failing = err("failing.pt", "def forward(self, x):\n    return x.reshape([7]), x\n");
  EXPECT_EQ(failing.rfind(path("failing.pt") + ": forward() failed", 0), 0u) << failing;
  EXPECT_NE(failing.find("is invalid for input of size"), std::string::npos) << failing;  // the cause
  EXPECT_EQ(failing.find('\n'), std::string::npos) << failing;
}

TEST_F(FfdModelFiles, OptionsOutOfRangeAreRefused) {
  const std::string model = cellRedModel();
  EXPECT_THROW(FfdDetector({model, 0, -1.0, 0}), std::invalid_argument);
  EXPECT_THROW(FfdDetector({model, 1, 1.5, 0}), std::invalid_argument);
  EXPECT_THROW(FfdDetector({model, 1, -1.0, 16}), std::invalid_argument);
  FfdDetector bigger({model, 1, -1.0, 640});
  EXPECT_EQ(bigger.inputSize(), 640);
}

TEST_F(FfdModelFiles, FactoryNamesFfd) {
  EXPECT_EQ(detectorNames(), (std::vector<std::string>{"color", "ffd"}));
  DetectorChoice choice;
  choice.name = "ffd";
  EXPECT_THROW(makeFruitDetector(choice), std::invalid_argument);  // callers resolve the committed model
  choice.model = cellRedModel();
  choice.min_confidence = 0.7;
  const auto det = makeFruitDetector(choice);
  EXPECT_EQ(det->name(), "ffd");
  EXPECT_DOUBLE_EQ(dynamic_cast<FfdDetector&>(*det).minConfidence(), 0.7);
  choice.name = "yolo";
  try {
    makeFruitDetector(choice);
    FAIL() << "no error for an unknown detector";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("available: color, ffd"), std::string::npos) << e.what();
  }
}

// ---- the committed model --------------------------------------------------------------------

TEST(FfdCommittedModel, GivesTheCommittedOutputsOnTheCommittedFrame) {
  const std::string root = DRONEBEE_SOURCE_DIR;
  const std::string model = root + "/" + kFfdCommittedModel;
  const std::string expected_path = root + "/tests/data/ffd/expected_detections.json";
  if (!fs::exists(model) || !fs::exists(expected_path)) {
    GTEST_SKIP() << "the trained FFD model (" << kFfdCommittedModel
                 << ") or its expected outputs (tests/data/ffd/expected_detections.json, written by the "
                    "training export) are not committed yet";
  }
  nlohmann::json expected;
  std::ifstream(expected_path) >> expected;
  const std::string image_path = root + "/tests/data/ffd/" + expected.at("image").get<std::string>();
  const cv::Mat bgr = cv::imread(image_path, cv::IMREAD_COLOR);
  ASSERT_FALSE(bgr.empty()) << image_path;
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Image im;
  im.width = rgb.cols;
  im.height = rgb.rows;
  im.channels = 3;
  im.data.assign(rgb.data, rgb.data + rgb.total() * 3);

  FfdDetector det({model, 1, expected.at("threshold").get<double>(), expected.at("input_size").get<int>()});
  const auto dets = det.detect(im);
  const auto& want = expected.at("detections");
  ASSERT_EQ(dets.size(), want.size());
  for (std::size_t i = 1; i < dets.size(); ++i) EXPECT_GE(dets[i - 1].confidence, dets[i].confidence) << i;
  // The export runs the same libtorch, but not the same optimized graph: boxes agree to a pixel
  // (a float landing on a pixel edge), scores to float rounding, and two near-equal scores may
  // swap places, so each expected detection is matched to one of ours rather than by index.
  std::vector<bool> used(dets.size(), false);
  for (std::size_t k = 0; k < want.size(); ++k) {
    const auto& b = want[k].at("bbox");
    const double score = want[k].at("score").get<double>();
    bool found = false;
    for (std::size_t i = 0; i < dets.size() && !found; ++i) {
      const FruitDetection& d = dets[i];
      if (used[i] || std::abs(d.confidence - score) > 1e-4) continue;
      if (std::abs(d.x_min - b[0].get<int>()) > 1 || std::abs(d.y_min - b[1].get<int>()) > 1 ||
          std::abs(d.x_max - b[2].get<int>()) > 1 || std::abs(d.y_max - b[3].get<int>()) > 1)
        continue;
      used[i] = found = true;
    }
    EXPECT_TRUE(found) << "expected detection " << k << " " << b.dump() << " score " << score << " not found";
  }
}

}  // namespace
}  // namespace dronebee::perception
