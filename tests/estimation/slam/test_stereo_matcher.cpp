// Stereo matching on rendered rectified pairs: the disparity of matched features equals
// f B / z (z from the renderer's depth), and mismatched inputs are clear errors.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "estimation/slam/front_end.hpp"
#include "estimation/slam/stereo_matcher.hpp"
#include "rendered_pair.hpp"

namespace dronebee::estimation::slam {
namespace {

struct Errors {
  std::vector<double> abs;  // |disparity - f B / z|, px
  int matches = 0;
};

Errors matchErrors(const testing::RenderedPair& pair, std::vector<StereoMatch>* matches_out = nullptr) {
  // The wall's bricks are low in contrast: a lower threshold than the default finds enough.
  FrontEndParams params;
  params.fast.threshold = 8;
  FrontEnd left(params, pair.left.width, pair.left.height);
  FrontEnd right(params, pair.left.width, pair.left.height);
  left.extract(pair.left.view());
  right.extract(pair.right.view());
  StereoMatcher matcher{StereoMatchParams{}};
  std::vector<StereoMatch> matches;
  matcher.match(left.features(), left.pyramid(), right.features(), right.pyramid(), matches);
  Errors e;
  e.matches = static_cast<int>(matches.size());
  for (const StereoMatch& m : matches) {
    const Feature& f = left.features().features[static_cast<std::size_t>(m.left)];
    const double z = pair.depthAt(f.x, f.y);
    e.abs.push_back(std::abs(m.disparity - pair.fx * pair.baseline / z));
  }
  if (matches_out) *matches_out = matches;
  return e;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

TEST(SlamStereoMatcher, DisparityOnARenderedPairIsFocalTimesBaselineOverDepth) {
  const sim::SimulatorConfig cfg = testing::defaultSimConfig();
  const sim::World world(cfg.world, 3);
  for (double distance : {0.7, 1.2, 2.0}) {
    const testing::RenderedPair pair =
        testing::renderPair(world, testing::facingWall(cfg, distance), cfg.sensors.stereo);
    const Errors e = matchErrors(pair);
    ASSERT_GE(e.matches, 10) << distance << " m";
    const double within =
        static_cast<double>(std::count_if(e.abs.begin(), e.abs.end(), [](double x) { return x <= 0.1; })) /
        e.abs.size();
    // Over the wall (a plane at a known depth) the typical match is within 0.1 px of f B / z; a
    // few stay off by whole bricks (repeated texture the SAD cost cannot tell apart).
    EXPECT_LE(quantile(e.abs, 0.5), 0.1) << distance << " m";
    EXPECT_GE(within, 0.6) << distance << " m";
    EXPECT_LE(quantile(e.abs, 0.9), 0.5) << distance << " m";
  }
}

TEST(SlamStereoMatcher, MismatchedInputsAreClearErrors) {
  const testing::GreyImage im = testing::blocksImage(432, 240, 1);
  FrontEnd a(FrontEndParams{}, 432, 240), b(FrontEndParams{}, 400, 240);
  const testing::GreyImage other = testing::blocksImage(400, 240, 2);
  a.extract(im.view());
  b.extract(other.view());
  StereoMatcher matcher{StereoMatchParams{}};
  std::vector<StereoMatch> out;
  EXPECT_THROW(matcher.match(a.features(), a.pyramid(), b.features(), b.pyramid(), out), std::invalid_argument);
  StereoMatchParams bad;
  bad.max_disparity = -1;
  EXPECT_THROW(StereoMatcher{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace dronebee::estimation::slam
