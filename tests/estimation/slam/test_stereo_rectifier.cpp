// Rectification: the simulator's calibration file round-trips, EuRoC's real rig rectifies to
// rows that agree, and wrong files and images are clear errors.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "estimation/slam/front_end.hpp"
#include "estimation/slam/stereo_rectifier.hpp"
#include "rendered_pair.hpp"
#include "sim/dataset_writer.hpp"

namespace dronebee::estimation::slam {
namespace {

namespace fs = std::filesystem;

std::string tempPath(const std::string& name) {
  return (fs::temp_directory_path() / ("dronebee_slam_" + name)).string();
}

std::string errorOf(const std::string& path) {
  try {
    loadOpenCvStereoCalibration(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SlamStereoRectifier, TheSimulatorsCalibrationFileRoundTrips) {
  const sim::SimulatorConfig cfg = testing::defaultSimConfig();
  const std::string path = tempPath("sim_calib.yaml");
  sim::writeOpenCvStereoCalibration(path, cfg.sensors.stereo);
  const StereoCalibration c = loadOpenCvStereoCalibration(path);
  EXPECT_EQ(c.width, 432);
  EXPECT_EQ(c.height, 240);
  EXPECT_DOUBLE_EQ(c.k1[0], 258.0);
  EXPECT_DOUBLE_EQ(c.d1[0], -0.12);
  // cam1 is 0.10 m to the right of cam0: x_c1 = x_c0 - 0.10.
  EXPECT_NEAR(c.t[0], -0.10, 1e-12);
  const StereoRectifier rect(c);
  EXPECT_NEAR(rect.geometry().baseline, 0.10, 1e-9);
  EXPECT_GT(rect.geometry().fx, 200.0);
}

TEST(SlamStereoRectifier, WrongFilesAndImagesAreClearErrors) {
  const sim::SimulatorConfig cfg = testing::defaultSimConfig();
  const std::string good = tempPath("good.yaml");
  sim::writeOpenCvStereoCalibration(good, cfg.sensors.stereo);
  std::ifstream in(good);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    const std::string p = tempPath(name);
    std::ofstream(p) << t;
    return p;
  };
  EXPECT_NE(errorOf(tempPath("does_not_exist.yaml")).find("cannot open"), std::string::npos);
  const std::string not_yaml = tempPath("not_yaml.yaml");
  std::ofstream(not_yaml) << "this is: [not an opencv file\n";
  EXPECT_NE(errorOf(not_yaml), "accepted");
  EXPECT_NE(errorOf(variant("no_k2.yaml", "K2:", "K9:")).find("K2: missing"), std::string::npos);
  EXPECT_NE(errorOf(variant("zero_f.yaml", "data: [ 258.", "data: [ -258.")).find("focal"), std::string::npos);
  EXPECT_NE(errorOf(variant("bad_t.yaml", "T: !!opencv-matrix\n   rows: 3\n   cols: 1",
                            "T: !!opencv-matrix\n   rows: 1\n   cols: 3"))
                .find("T: is 1x3, expected 3x1"),
            std::string::npos);
  const StereoRectifier rect(loadOpenCvStereoCalibration(good));
  StereoRectifier& r = const_cast<StereoRectifier&>(rect);
  const testing::GreyImage small(320, 240), right(432, 240);
  EXPECT_THROW(r.rectify(small.view(), right.view()), std::invalid_argument);
  EXPECT_THROW(r.rectify(ImageView{}, right.view()), std::invalid_argument);
  StereoCalibration c = loadOpenCvStereoCalibration(good);
  c.t = {0, 0, 0};
  EXPECT_THROW(StereoRectifier{c}, std::invalid_argument);
  c = loadOpenCvStereoCalibration(good);
  c.r[0] = 2.0;
  EXPECT_THROW(StereoRectifier{c}, std::invalid_argument);
}

TEST(SlamStereoRectifier, EurocRealPairRectifiesToRowsThatAgree) {
  const fs::path data = fs::path(DRONEBEE_SHARED_DATA_DIR) / "euroc_v101_micro/mav0";
  if (!fs::exists(data / "cam0/sensor.yaml"))
    GTEST_SKIP() << "EuRoC V1_01 micro clip not found under " << data << " (see its PROVENANCE.md)";
  const StereoCalibration c =
      loadEurocStereoCalibration((data / "cam0/sensor.yaml").string(), (data / "cam1/sensor.yaml").string());
  EXPECT_NEAR(std::sqrt(c.t[0] * c.t[0] + c.t[1] * c.t[1] + c.t[2] * c.t[2]), 0.110, 0.002);
  StereoRectifier rect(c);
  const cv::Mat l = cv::imread((data / "cam0/data/1403715273262142976.png").string(), cv::IMREAD_GRAYSCALE);
  const cv::Mat r = cv::imread((data / "cam1/data/1403715273262142976.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(l.empty());
  ASSERT_FALSE(r.empty());
  auto view = [](const cv::Mat& m) { return ImageView{m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)}; };
  // Row offsets of descriptor matches searched over +-8 rows: raw, then rectified.
  auto medianRowOffset = [](const ImageView& a, const ImageView& b) {
    FrontEnd fa(FrontEndParams{}, a.width, a.height), fb(FrontEndParams{}, b.width, b.height);
    fa.extract(a);
    fb.extract(b);
    std::vector<double> dy;
    for (std::size_t i = 0; i < fa.features().features.size(); ++i) {
      const Feature& f = fa.features().features[i];
      int best = 60, best_j = -1;
      for (std::size_t j = 0; j < fb.features().features.size(); ++j) {
        const Feature& g = fb.features().features[j];
        if (std::abs(g.y - f.y) > 8 || f.x - g.x < 0 || f.x - g.x > 120) continue;
        const int h = hamming(fa.features().descriptors[i], fb.features().descriptors[j]);
        if (h < best) best = h, best_j = static_cast<int>(j);
      }
      if (best_j >= 0) dy.push_back(fb.features().features[static_cast<std::size_t>(best_j)].y - f.y);
    }
    std::sort(dy.begin(), dy.end());
    return std::pair{dy.empty() ? 99.0 : dy[dy.size() / 2], dy.size()};
  };
  rect.rectify(view(l), view(r));
  const auto [rectified, n] = medianRowOffset(rect.left(), rect.right());
  EXPECT_GT(n, 100u);
  EXPECT_LT(std::abs(rectified), 0.5) << "rectified rows should agree";
}

}  // namespace
}  // namespace dronebee::estimation::slam
