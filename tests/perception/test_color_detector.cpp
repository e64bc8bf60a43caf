// The colour-and-shape detector on rendered frames with known apples: none, one, many, partly
// occluded, cut by the image border, under other lighting; and bad input.
#include <algorithm>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "experiments/perception/detection_metrics.hpp"
#include "perception/color_apple_detector.hpp"
#include "perception_test_util.hpp"

namespace dronebee::perception {
namespace {

using testing::RigScene;
using namespace dronebee::experiments;  // the detection metrics live with the experiments

double bestIou(const std::vector<services::FruitDetection>& dets, const services::AppleBox& g) {
  double best = 0;
  for (const auto& d : dets) best = std::max(best, iou(d, g));
  return best;
}

std::vector<services::FruitDetection> confident(std::vector<services::FruitDetection> d, double c = 0.3) {
  d.erase(std::remove_if(d.begin(), d.end(), [&](const auto& x) { return x.confidence < c; }), d.end());
  return d;
}

TEST(ColorDetector, NoApplesNoConfidentDetections) {
  RigScene scene;
  scene.hideApples();
  const auto f = scene.render();
  ASSERT_TRUE(f.labels.boxes.empty());
  ColorAppleDetector det;
  EXPECT_TRUE(confident(det.detect(f.color)).empty());
}

TEST(ColorDetector, OneAppleGivesOneTightBox) {
  RigScene scene;
  scene.hideApples();
  scene.placeInView(0, {0.0, 0.0, 0.5});  // in front of the leaves, 0.5 m ahead
  const auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 1u);
  ColorAppleDetector det;
  const auto d = confident(det.detect(f.color));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_GT(iou(d[0], f.labels.boxes[0]), 0.8);
  EXPECT_GT(d[0].confidence, 0.5);
  EXPECT_NEAR(d[0].radius_px, 0.5 * d[0].width(), 1.5);
}

TEST(ColorDetector, ManyApplesAllFound) {
  RigScene scene;
  scene.hideApples();
  std::size_t k = 0;
  for (double x : {-0.25, 0.0, 0.25}) {
    for (double y : {-0.12, 0.1}) scene.placeInView(k++, {x, y, 0.6});
  }
  const auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), k);
  ColorAppleDetector det;
  const auto d = confident(det.detect(f.color));
  EXPECT_EQ(d.size(), k);
  for (const auto& g : f.labels.boxes) EXPECT_GT(bestIou(d, g), 0.7) << "apple " << g.id;
}

/// Paints artificial-leaf green over every pixel of `f` for which `covered(x, y)` holds.
template <class Covered>
void paintLeaf(sim::LabelledRgbdFrame& f, Covered covered) {
  for (int y = 0; y < f.color.height; ++y) {
    for (int x = 0; x < f.color.width; ++x) {
      if (!covered(x, y)) continue;
      std::uint8_t* p = &f.color.data[static_cast<std::size_t>(3 * (y * f.color.width + x))];
      p[0] = 55, p[1] = 120, p[2] = 40;
    }
  }
}

TEST(ColorDetector, PartlyOccludedApplesAreFound) {
  // Leaves painted over rendered apples: a band across the middle (splits the blob in two) and a
  // cover over the top 40 %. The box to find is the visible part, as the ground truth defines it.
  RigScene scene;
  scene.hideApples();
  scene.placeInView(0, {-0.15, 0.0, 0.6});
  scene.placeInView(1, {0.15, 0.0, 0.6});
  auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 2u);
  auto paintRect = [&](int x0, int y0, int x1, int y1) {
    paintLeaf(f, [&](int x, int y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; });
  };
  services::AppleBox band = f.labels.boxes[0], cover = f.labels.boxes[1];
  if (band.x_min > cover.x_min) std::swap(band, cover);
  const int bh = band.y_max - band.y_min + 1, ch = cover.y_max - cover.y_min + 1;
  paintRect(band.x_min - 2, band.y_min + 2 * bh / 5, band.x_max + 2, band.y_min + bh / 2);
  paintRect(cover.x_min - 2, cover.y_min - 2, cover.x_max + 2, cover.y_min + 2 * ch / 5);
  cover.y_min += 2 * ch / 5 + 1;
  ColorAppleDetector det;
  const auto d = confident(det.detect(f.color), 0.2);
  EXPECT_EQ(d.size(), 2u);
  EXPECT_GT(bestIou(d, band), 0.7);  // the two halves were joined again
  EXPECT_GT(bestIou(d, cover), 0.7);
}

// The box of the pixels of apple `g` that are still apple-coloured after leaves were painted on.
services::AppleBox visibleBox(const sim::LabelledRgbdFrame& f, const services::AppleBox& g,
                              const std::function<bool(int, int)>& covered) {
  services::AppleBox v = g;
  v.x_min = v.y_min = 1 << 20;
  v.x_max = v.y_max = -1;
  for (int y = 0; y < f.labels.height; ++y) {
    for (int x = 0; x < f.labels.width; ++x) {
      if (f.labels.instance_mask[static_cast<std::size_t>(y * f.labels.width + x)] != g.id + 1) continue;
      if (covered(x, y)) continue;
      v.x_min = std::min(v.x_min, x), v.x_max = std::max(v.x_max, x);
      v.y_min = std::min(v.y_min, y), v.y_max = std::max(v.y_max, y);
    }
  }
  return v;
}

TEST(ColorDetector, SliversOnBothSidesOfALeafAreOneApple) {
  // A leaf over the middle 60 % of an apple leaves two thin crescents, each far narrower than the
  // apple (the box rule cannot join them); they lie on one circle, so they are one apple.
  RigScene scene;
  scene.hideApples();
  scene.placeInView(0, {0.0, 0.0, 0.5});
  auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 1u);
  const services::AppleBox g = f.labels.boxes[0];
  const int w = g.x_max - g.x_min + 1;
  const int lx0 = g.x_min + w / 5, lx1 = g.x_max - w / 5;
  auto covered = [&](int x, int y) { return x >= lx0 && x <= lx1 && y >= g.y_min - 3 && y <= g.y_max + 3; };
  paintLeaf(f, covered);
  const services::AppleBox seen = visibleBox(f, g, covered);
  ASSERT_EQ(seen.x_max - seen.x_min + 1, w);  // the crescents still span the apple's width
  ColorAppleDetector det;
  const auto d = det.detect(f.color);
  int overlapping = 0;
  for (const auto& x : d) overlapping += iou(x, seen) > 0.05;
  EXPECT_EQ(overlapping, 1) << "the two crescents were reported apart";
  EXPECT_GT(bestIou(d, seen), 0.8);
}

TEST(ColorDetector, YellowTopCutOffByALeafStaysWithItsApple) {
  // A bicoloured apple: its top is golden (weak skin only, no strong red to start a blob of its
  // own) and a leaf across the middle cuts it off from the red bottom. The top lies on the same
  // circle as the bottom, so the box is the whole visible apple, not its red bottom alone.
  RigScene scene;
  scene.hideApples();
  scene.placeInView(0, {0.0, 0.0, 0.5});
  auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 1u);
  const services::AppleBox g = f.labels.boxes[0];
  const int h = g.y_max - g.y_min + 1;
  const int ly0 = g.y_min + 9 * h / 20, ly1 = g.y_min + 3 * h / 5;
  auto covered = [&](int x, int y) { return y >= ly0 && y <= ly1 && x >= g.x_min - 3 && x <= g.x_max + 3; };
  for (int y = 0; y < f.color.height; ++y) {
    for (int x = 0; x < f.color.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * f.color.width + x);
      std::uint8_t* p = &f.color.data[3 * i];
      if (y < ly0 && f.labels.instance_mask[i] == g.id + 1) {
        p[0] = 200, p[1] = 160, p[2] = 60;  // golden: (R - B) / R = 0.7, (R - G) / R = 0.2
      }
    }
  }
  paintLeaf(f, covered);
  ASSERT_EQ(classifySkin(200, 160, 60, AppleColorParams{}), SkinClass::kWeak);
  const services::AppleBox seen = visibleBox(f, g, covered);
  ColorAppleDetector det;
  const auto d = det.detect(f.color);
  EXPECT_GT(bestIou(d, seen), 0.8);
}

TEST(ColorDetector, TwoApplesCutByOneBorderStayTwo) {
  // Two apples cut by the left border, one above the other: their hull shares the border's
  // straight edge and a large circle passes near both outer arcs, but each is round on its own.
  RigScene scene;
  scene.hideApples();
  const auto& k = scene.config.sensors.rgbd.color.intrinsics;
  const double z = 0.6;
  scene.placeInView(0, {(3.0 - k.cx) / k.fx * z, -0.06, z});
  scene.placeInView(1, {(3.0 - k.cx) / k.fx * z, 0.04, z});
  const auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 2u);
  ColorAppleDetector det;
  const auto d = confident(det.detect(f.color), 0.2);
  EXPECT_EQ(d.size(), 2u);
  for (const auto& g : f.labels.boxes) EXPECT_GT(bestIou(d, g), 0.7) << "apple " << g.id;
}

TEST(ColorDetector, AppleCutByTheImageBorder) {
  RigScene scene;
  scene.hideApples();
  const auto& k = scene.config.sensors.rgbd.color.intrinsics;
  const double z = 0.6;
  // Centre 8 px inside the left border: about a third of the disc is out of the image.
  scene.placeInView(0, {(8.0 - k.cx) / k.fx * z, 0.0, z});
  const auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 1u);
  ColorAppleDetector det;
  const auto d = confident(det.detect(f.color), 0.2);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].x_min, 0);
  EXPECT_GT(iou(d[0], f.labels.boxes[0]), 0.7);
  // The fitted disc reaches beyond the border, centred near the true centre.
  EXPECT_NEAR(d[0].center_x, 8.0, 3.0);
}

TEST(ColorDetector, AppleMostlyOutsideTheImageIsStillConfident) {
  // Centre 8 px outside the right border: well under half of the disc shows. Roundness is judged
  // on the part of the fitted disc inside the image, so the sliver is not doubted for being cut.
  RigScene scene;
  scene.hideApples();
  const auto& k = scene.config.sensors.rgbd.color.intrinsics;
  const double z = 0.6;
  scene.placeInView(0, {(k.width - 1 + 8.0 - k.cx) / k.fx * z, 0.0, z});
  const auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 1u);
  ColorAppleDetector det;
  const auto d = confident(det.detect(f.color));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].x_max, k.width - 1);
  EXPECT_GT(d[0].confidence, 0.6);  // as sure as of a whole apple (judging the box alone: ~0.4)
  EXPECT_GT(iou(d[0], f.labels.boxes[0]), 0.7);
}

TEST(ColorDetector, TinyAppleIsFound) {
  // Under the paper's "tiny" (15 x 15 px): an apple of 1.2 cm radius 0.6 m away spans ~12 px.
  RigScene scene;
  scene.hideApples();
  scene.world.apples()[0].radius = 0.012;
  scene.placeInView(0, {0.05, -0.05, 0.6});
  const auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 1u);
  const auto& g = f.labels.boxes[0];
  ASSERT_LT((g.x_max - g.x_min + 1) * (g.y_max - g.y_min + 1), 15 * 15);
  ColorAppleDetector det;
  const auto d = confident(det.detect(f.color));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_GT(iou(d[0], g), 0.6);
}

// Paints a poster-like patch: a flat colour just at the skin threshold plus pixel noise, so that
// pixels flip between "weak skin" and "not skin" at random, as the simulator's yellow and
// brown-red wall posters behind the rig do (measured there: about 15-40 % of a poster's pixels
// pass as weak skin, a few as strong).
void paintSpeckledPoster(services::Image& img, int x0, int y0, int x1, int y1, const double (&base)[3],
                         std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 6.0);
  for (int y = std::max(0, y0); y <= std::min(img.height - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(img.width - 1, x1); ++x) {
      std::uint8_t* p = &img.data[static_cast<std::size_t>(3 * (y * img.width + x))];
      for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(std::clamp(base[c] + noise(rng), 0.0, 255.0));
    }
  }
}

TEST(ColorDetector, AppleTouchingASpeckledPosterKeepsItsOwnBox) {
  // A poster patch as large as the apple touching its right side and another bridging two apples:
  // neither may grow the apples' boxes or join them into one.
  RigScene scene;
  scene.hideApples();
  scene.placeInView(0, {-0.15, 0.0, 0.6});
  scene.placeInView(1, {0.05, 0.0, 0.6});
  scene.placeInView(2, {0.18, 0.0, 0.6});
  auto f = scene.render();
  ASSERT_EQ(f.labels.boxes.size(), 3u);
  std::vector<services::AppleBox> g = f.labels.boxes;
  std::sort(g.begin(), g.end(), [](const auto& a, const auto& b) { return a.x_min < b.x_min; });
  const int w0 = g[0].x_max - g[0].x_min + 1;
  const double yellow[3] = {160, 150, 80}, brown_red[3] = {150, 112, 82};
  paintSpeckledPoster(f.color, g[0].x_max + 1, g[0].y_min - 4, g[0].x_max + w0, g[0].y_max + 4, yellow, 7);
  paintSpeckledPoster(f.color, g[1].x_max + 1, g[1].y_min + 5, g[2].x_min - 1, g[1].y_max - 5, brown_red, 8);
  ColorAppleDetector det;
  const auto d = confident(det.detect(f.color));
  EXPECT_EQ(d.size(), 3u);
  for (const auto& a : g) EXPECT_GT(bestIou(d, a), 0.8) << "apple " << a.id;
}

TEST(ColorDetector, SameAnswerUnderDimmerAndBrighterLight) {
  RigScene scene;
  scene.hideApples();
  scene.placeInView(0, {-0.1, 0.0, 0.6});
  scene.placeInView(1, {0.15, 0.05, 0.8});
  const auto f = scene.render();
  ColorAppleDetector det;
  const auto base = confident(det.detect(f.color));
  ASSERT_EQ(base.size(), 2u);
  for (double gain : {0.45, 1.3}) {
    services::Image img = f.color;
    for (auto& v : img.data) v = static_cast<std::uint8_t>(std::min(255.0, v * gain));
    const auto d = confident(det.detect(img));
    ASSERT_EQ(d.size(), 2u) << "gain " << gain;
    for (const auto& g : f.labels.boxes) EXPECT_GT(bestIou(d, g), 0.7) << "gain " << gain;
  }
}

TEST(ColorDetector, RejectsImagesItCannotRead) {
  ColorAppleDetector det;
  services::Image grey;
  grey.width = 4;
  grey.height = 4;
  grey.channels = 1;
  grey.data.assign(16, 0);
  EXPECT_THROW(det.detect(grey), std::invalid_argument);
  services::Image truncated = grey;
  truncated.channels = 3;
  EXPECT_THROW(det.detect(truncated), std::invalid_argument);
  EXPECT_EQ(det.name(), "color");
}

TEST(DetectionMetrics, PerfectAndEmptyDetectorsScoreOneAndZero) {
  services::AppleBox g;
  g.id = 1;
  g.x_min = 10, g.y_min = 10, g.x_max = 29, g.y_max = 29;
  g.visible_pixels = 300;
  services::FruitDetection d;
  d.x_min = 10, d.y_min = 10, d.x_max = 29, d.y_max = 29;
  d.confidence = 0.9;
  DetectionEvaluator perfect, empty;
  perfect.addFrame({d}, {g});
  empty.addFrame({}, {g});
  const auto all = defaultSizeRanges().front();
  EXPECT_NEAR(perfect.score(all).ap50, 1.0, 1e-9);
  EXPECT_NEAR(perfect.score(all).ap50_95, 1.0, 1e-9);
  EXPECT_EQ(empty.score(all).ap50, 0.0);
  // Shifted by 5 px of 20: IoU 0.6, a hit at 0.5 but not at 0.75.
  d.x_min += 5, d.x_max += 5;
  DetectionEvaluator shifted;
  shifted.addFrame({d}, {g});
  EXPECT_NEAR(iou(d, g), 0.6, 1e-9);
  EXPECT_NEAR(shifted.score(all).ap50, 1.0, 1e-9);
  EXPECT_NEAR(shifted.score(all).ap50_95, 0.3, 1e-9);  // hits at 0.50, 0.55, 0.60
}

// Hand-built frames for the ranking cases: 20 x 20 px boxes, apart unless placed on each other.
// The expected APs are worked by hand from COCO's rule (precision made non-increasing from the
// right, then sampled at recall 0, 0.01, ..., 1 and averaged over the 101 points) and agree with
// the reference scorer (../shared/tools/coco_ap.py) on the same boxes.
services::AppleBox truthAt(int x, int visible_pixels = 300) {
  services::AppleBox g;
  g.x_min = x, g.y_min = 10, g.x_max = x + 19, g.y_max = 29;
  g.visible_pixels = visible_pixels;
  return g;
}

services::FruitDetection detectionAt(int x, double confidence) {
  services::FruitDetection d;
  d.x_min = x, d.y_min = 10, d.x_max = x + 19, d.y_max = 29;
  d.confidence = confidence;
  return d;
}

double ap50(const std::vector<services::FruitDetection>& dets, const std::vector<services::AppleBox>& truth) {
  DetectionEvaluator e;
  e.addFrame(dets, truth);
  return e.score(defaultSizeRanges().front()).ap50;
}

constexpr int kA = 10, kB = 60, kSmall = 110, kNothing = 300;  // x of the boxes

TEST(DetectionMetrics, AFalsePositiveCostsAccordingToItsRank) {
  const std::vector<services::AppleBox> two{truthAt(kA), truthAt(kB)};
  // Ranked above both hits: precision 0, 1/2, 2/3 at recall 0, 1/2, 1; interpolated 2/3 at every
  // recall, so AP = 2/3 (a third below the perfect detector's 1).
  EXPECT_NEAR(ap50({detectionAt(kNothing, 0.9), detectionAt(kA, 0.8), detectionAt(kB, 0.7)}, two), 2.0 / 3.0, 1e-12);
  // Ranked below both: recall 1 is reached at precision 1 before it, so it costs nothing.
  EXPECT_NEAR(ap50({detectionAt(kA, 0.9), detectionAt(kB, 0.8), detectionAt(kNothing, 0.1)}, two), 1.0, 1e-12);
  // Between them: precision 1 for recall 0..0.50 (51 points), 2/3 for 0.51..1 (50 points).
  EXPECT_NEAR(ap50({detectionAt(kA, 0.9), detectionAt(kNothing, 0.8), detectionAt(kB, 0.7)}, two),
              (51.0 + 50.0 * 2.0 / 3.0) / 101.0, 1e-12);
}

TEST(DetectionMetrics, DetectionsAreRankedAcrossFramesByConfidence) {
  // Frame 1: a hit at 0.6; frame 2: its apple missed, a false positive at 0.9. Ranked together:
  // precision 0 then 1/2, recall 0 then 1/2 of the 2 apples, so 0.5 for recall 0..0.50, 0 after.
  DetectionEvaluator e;
  e.addFrame({detectionAt(kA, 0.6)}, {truthAt(kA)});
  e.addFrame({detectionAt(kNothing, 0.9)}, {truthAt(kB)});
  const DetectionScores s = e.score(defaultSizeRanges().front());
  EXPECT_NEAR(s.ap50, 51.0 * 0.5 / 101.0, 1e-12);
  EXPECT_EQ(s.ground_truth, 2);
  EXPECT_EQ(s.detections, 2);
  EXPECT_NEAR(s.precision, 0.5, 1e-12);
  EXPECT_NEAR(s.recall, 0.5, 1e-12);
}

TEST(DetectionMetrics, ADuplicateOnAnAppleIsAFalsePositive) {
  // The first (higher) detection takes the apple, the second finds it taken.
  DetectionEvaluator e;
  e.addFrame({detectionAt(kA, 0.9), detectionAt(kA, 0.8)}, {truthAt(kA)});
  const DetectionScores s = e.score(defaultSizeRanges().front());
  EXPECT_NEAR(s.ap50, 1.0, 1e-12);  // ranked below the only hit: free for AP...
  EXPECT_EQ(s.detections, 2);
  EXPECT_NEAR(s.precision, 0.5, 1e-12);  // ...but not for precision
  // Ranked above the other apple's hit it costs as any false positive there does.
  EXPECT_NEAR(ap50({detectionAt(kA, 0.9), detectionAt(kA, 0.8), detectionAt(kB, 0.7)}, {truthAt(kA), truthAt(kB)}),
              (51.0 + 50.0 * 2.0 / 3.0) / 101.0, 1e-12);
}

TEST(DetectionMetrics, AnIgnoredAppleAbsorbsOneDetectionNotItsDuplicates) {
  // An apple showing 10 px (under the evaluator's 25) is ignored: one detection on it is neither
  // right nor wrong. As in COCO (non-crowd boxes are matched at most once), a second detection
  // on it is a false positive; here ranked above the one hit, it halves AP (precision 0 then 1/2
  // at recall 0 then 1). Counting it free would let a detector repeat boxes on small apples.
  const std::vector<services::AppleBox> truth{truthAt(kA), truthAt(kSmall, 10)};
  EXPECT_NEAR(ap50({detectionAt(kSmall, 0.9), detectionAt(kA, 0.7)}, truth), 1.0, 1e-12);
  EXPECT_NEAR(ap50({detectionAt(kSmall, 0.9), detectionAt(kSmall, 0.8), detectionAt(kA, 0.7)}, truth), 0.5, 1e-12);
  DetectionEvaluator e;
  e.addFrame({detectionAt(kSmall, 0.9), detectionAt(kSmall, 0.8), detectionAt(kA, 0.7)}, truth);
  const DetectionScores s = e.score(defaultSizeRanges().front());
  EXPECT_EQ(e.ignoredBoxes(), 1);
  EXPECT_EQ(s.ground_truth, 1);
  EXPECT_EQ(s.detections, 2);  // the duplicate and the hit; the absorbed one is not counted
  EXPECT_NEAR(s.precision, 0.5, 1e-12);
}

}  // namespace
}  // namespace dronebee::perception
