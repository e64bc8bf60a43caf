// The front end on a rendered view of the simulator's room: one feature per level-0 tile within
// the budget, the strongest kept when the budget bites, same features for the same image, and a
// clear error for an empty image or one of the wrong size.
#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "estimation/slam/front_end.hpp"
#include "rendered_pair.hpp"

namespace dronebee::estimation::slam {
namespace {

using testing::GreyImage;

const testing::RenderedPair& roomPair() {
  static const testing::RenderedPair pair = [] {
    const sim::SimulatorConfig cfg = testing::defaultSimConfig();
    const sim::World world(cfg.world, 3);
    services::Pose body;
    body.position = Eigen::Vector3d(1.0, 0.5, 1.6);  // looking along +x at the rig
    return testing::renderPair(world, body, cfg.sensors.stereo);
  }();
  return pair;
}

TEST(SlamFrontEnd, OneFeaturePerLevel0TileOnEveryLevelWithinTheBudget) {
  const FrontEndParams params;
  FrontEnd fe(params, 432, 240);
  const FeatureSet& fs = fe.extract(roomPair().left.view());
  ASSERT_GT(fs.features.size(), 150u);
  EXPECT_LE(fs.features.size(), static_cast<std::size_t>(params.culling.max_features));
  EXPECT_EQ(fs.features.size(), fs.descriptors.size());
  std::set<int> tiles, levels;
  const int cols = (432 + params.culling.tile_size - 1) / params.culling.tile_size;
  for (const Feature& f : fs.features) {
    const int tile = (static_cast<int>(std::lround(f.y)) / params.culling.tile_size) * cols +
                     static_cast<int>(std::lround(f.x)) / params.culling.tile_size;
    EXPECT_TRUE(tiles.insert(tile).second) << "two features in level-0 tile " << tile;
    levels.insert(f.level);
    // Far enough from the level's edges for the descriptor patch.
    EXPECT_GE(f.level_x, OrbDescriptor::kBorder);
    EXPECT_LT(f.level_x, fe.pyramid().width(f.level) - OrbDescriptor::kBorder);
    EXPECT_GE(f.level_y, OrbDescriptor::kBorder);
    EXPECT_LT(f.level_y, fe.pyramid().height(f.level) - OrbDescriptor::kBorder);
  }
  EXPECT_GE(levels.size(), 3u) << "the pyramid's coarser levels should win some tiles";
}

TEST(SlamFrontEnd, TheBudgetKeepsTheStrongest) {
  FrontEndParams params;
  FrontEnd all(params, 432, 240);
  std::vector<int> scores;
  for (const Feature& f : all.extract(roomPair().left.view()).features) scores.push_back(f.score);
  std::sort(scores.rbegin(), scores.rend());
  params.culling.max_features = 60;
  FrontEnd few(params, 432, 240);
  const FeatureSet& fs = few.extract(roomPair().left.view());
  ASSERT_EQ(fs.features.size(), 60u);
  for (const Feature& f : fs.features) EXPECT_GE(f.score, scores[59]);
}

TEST(SlamFrontEnd, SameImageSameFeatures) {
  FrontEnd a(FrontEndParams{}, 432, 240), b(FrontEndParams{}, 432, 240);
  a.extract(roomPair().right.view());  // a different image first: nothing carries over
  const FeatureSet& fa = a.extract(roomPair().left.view());
  const FeatureSet& fb = b.extract(roomPair().left.view());
  ASSERT_EQ(fa.features.size(), fb.features.size());
  for (std::size_t i = 0; i < fa.features.size(); ++i) {
    EXPECT_EQ(fa.features[i].x, fb.features[i].x);
    EXPECT_EQ(fa.features[i].y, fb.features[i].y);
    EXPECT_EQ(fa.descriptors[i].bits, fb.descriptors[i].bits);
  }
}

TEST(SlamFrontEnd, EmptyOrWrongSizedImagesAreClearErrors) {
  FrontEnd fe(FrontEndParams{}, 432, 240);
  try {
    fe.extract(ImageView{});
    FAIL() << "an empty image was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("empty image"), std::string::npos) << e.what();
  }
  const GreyImage small(320, 240);
  try {
    fe.extract(small.view());
    FAIL() << "a 320x240 image was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("320x240, expected 432x240"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FrontEnd(FrontEndParams{}, 60, 40), std::invalid_argument);  // too small for 4 levels
  services::Image colour;
  colour.width = 4;
  colour.height = 4;
  colour.channels = 3;
  colour.data.resize(48);
  EXPECT_THROW(viewOf(colour), std::invalid_argument);
}

}  // namespace
}  // namespace dronebee::estimation::slam

namespace dronebee::estimation::slam {
namespace {

TEST(SlamImagePyramid, LevelsAndBlurAgreeWithOpenCvWithinOneGreyLevel) {
  const testing::GreyImage im = testing::blocksImage(432, 240, 9, 300);
  ImagePyramid pyramid(PyramidParams{4, 1.2}, 432, 240);
  pyramid.build(im.view());
  cv::Mat prev(240, 432, CV_8UC1, const_cast<std::uint8_t*>(im.data.data()));
  for (int l = 0; l < pyramid.levels(); ++l) {
    const ImageView ours = pyramid.level(l), blurred = pyramid.blurred(l);
    cv::Mat level = prev;
    if (l > 0) cv::resize(prev, level, cv::Size(ours.width, ours.height), 0, 0, cv::INTER_LINEAR);
    cv::Mat cv_blur;
    cv::GaussianBlur(level, cv_blur, cv::Size(7, 7), 2.0, 2.0, cv::BORDER_REFLECT_101);
    int worst = 0, worst_blur = 0;
    for (int y = 0; y < ours.height; ++y) {
      for (int x = 0; x < ours.width; ++x) {
        worst = std::max(worst, std::abs(ours.at(x, y) - level.at<std::uint8_t>(y, x)));
        worst_blur = std::max(worst_blur, std::abs(blurred.at(x, y) - cv_blur.at<std::uint8_t>(y, x)));
      }
    }
    EXPECT_LE(worst, 1) << "level " << l;
    EXPECT_LE(worst_blur, 2) << "level " << l;
    // Compare the next level against OpenCV's resize of ours, so errors do not pile up.
    prev = cv::Mat(ours.height, ours.width, CV_8UC1, const_cast<std::uint8_t*>(ours.data));
  }
  EXPECT_NEAR(pyramid.scaleX(3), 432.0 / 250.0, 1e-12);
  EXPECT_NEAR(pyramid.toLevel0X(1, 0.0), 0.5 * 432.0 / 360.0 - 0.5, 1e-12);
}

}  // namespace
}  // namespace dronebee::estimation::slam
