// COCO box AP (experiments/perception/coco_evaluation.hpp) on hand-made cases whose figures are
// worked out below, and on a random case whose figures ../shared/tools/coco_ap.py gave (the
// fixtures in tests/data/coco/; the hand-made ones without crowd boxes score the same there).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/perception/coco_evaluation.hpp"
#include "experiments/perception/coco_json.hpp"

namespace dronebee::experiments {
namespace {

std::string fixture(const std::string& name) {
  return std::string(DRONEBEE_SOURCE_DIR) + "/tests/data/coco/" + name;
}

CocoBoxAp score(const std::string& gt, const std::string& pred) {
  return evaluateCocoBoxes(readCocoGroundTruth(fixture(gt)), readCocoResults(fixture(pred)));
}

// 101-point AP of a curve that is `p` up to recall `r` (a multiple of 0.01) and 0 after, percent.
double plateau(double p, int r_percent) {
  return 100.0 * p * (r_percent + 1) / 101.0;
}

constexpr double kTol = 1e-9;  // the figures are exact up to rounding (and COCO's 1 / (1 + eps))

// boxes_gt.json: image 1 holds a small box A (20 x 20) and a medium one B (50 x 50); image 2 a
// large one C (120 x 100) and a medium one D (40 x 40); image 3 nothing.

TEST(CocoBoxAp, PerfectDetectionsScoreHundredInEveryRange) {
  const CocoBoxAp a = score("boxes_gt.json", "boxes_pred_perfect.json");
  for (const double v : {a.ap, a.ap50, a.ap75, a.ap_small, a.ap_medium, a.ap_large}) EXPECT_NEAR(v, 100.0, kTol);
}

TEST(CocoBoxAp, NoDetectionsScoreZeroNotUndefined) {
  const CocoBoxAp a = score("boxes_gt.json", "boxes_pred_none.json");
  for (const double v : {a.ap, a.ap50, a.ap75, a.ap_small, a.ap_medium, a.ap_large}) EXPECT_EQ(v, 0.0);
}

TEST(CocoBoxAp, HalfTheBoxesFoundIsPrecisionOneUpToRecallHalf) {
  // A and C exactly: recall 0.5 at precision 1, so 51 of the 101 recall points (0..0.50) score 1.
  const CocoBoxAp a = score("boxes_gt.json", "boxes_pred_half.json");
  EXPECT_NEAR(a.ap, plateau(1.0, 50), kTol);
  EXPECT_NEAR(a.ap50, plateau(1.0, 50), kTol);
  EXPECT_NEAR(a.ap75, plateau(1.0, 50), kTol);
  // By size: each range holds only its own boxes; A and C matched to boxes ignored in the medium
  // range are not scored there (neither right nor wrong).
  EXPECT_NEAR(a.ap_small, 100.0, kTol);
  EXPECT_NEAR(a.ap_medium, 0.0, kTol);
  EXPECT_NEAR(a.ap_large, 100.0, kTol);
}

TEST(CocoBoxAp, ADuplicateIsAFalsePositive) {
  // A, A again, B, C, D by falling score: TP FP TP TP TP. Precision 1, 1/2, 2/3, 3/4, 4/5 at recall
  // 1/4, 1/4, 1/2, 3/4, 1; made monotone from the right: 1 up to recall 0.25 (26 points), 0.8
  // after (75 points). Were the copy ignored, AP would be 100.
  const CocoBoxAp a = score("boxes_gt.json", "boxes_pred_duplicates.json");
  EXPECT_NEAR(a.ap, 100.0 * (26 + 75 * 0.8) / 101.0, kTol);
  EXPECT_NEAR(a.ap_small, 100.0, kTol);  // the copy ranks after A's hit: it costs nothing there
}

TEST(CocoBoxAp, UnmatchedDetectionsOutsideARangeAreIgnoredInIt) {
  // A large false box (0.9) on image 1, a small false box (0.8) on image 2, then A (0.6).
  const CocoBoxAp a = score("boxes_gt.json", "boxes_pred_area.json");
  // All sizes: FP FP TP, recall 1/4 at precision 1/3.
  EXPECT_NEAR(a.ap, plateau(1.0 / 3.0, 25), kTol);
  // Small: the large false box is outside the range and matches nothing: ignored; the small
  // one counts: FP then TP, precision 1/2 at recall 1.
  EXPECT_NEAR(a.ap_small, 50.0, kTol);
  // Large: the large false box counts, A (matched to a box ignored there) does not: C is missed.
  EXPECT_NEAR(a.ap_large, 0.0, kTol);
  EXPECT_NEAR(a.ap_medium, 0.0, kTol);
}

TEST(CocoBoxAp, CrowdRegionsAbsorbDetectionsInsideThemAndAreNeverCounted) {
  // crowd_gt.json: a box A (40 x 40) and a crowd region R (200 x 200). Two detections inside R
  // (IoU with R by the standard union 0.02 and 0.04), one half inside it (intersection over its
  // own area 0.5), then A, last. Both inside R match it (a crowd region takes any number) and
  // are ignored; the half-inside one matches R at IoU 0.50 only and is a false positive at
  // 0.55 and above, ranking before A: AP 1 at 0.50, 1/2 at the nine others.
  const CocoBoxAp a = score("crowd_gt.json", "crowd_pred.json");
  EXPECT_NEAR(a.ap50, 100.0, kTol);
  EXPECT_NEAR(a.ap75, 50.0, kTol);
  EXPECT_NEAR(a.ap, 100.0 * (1.0 + 9 * 0.5) / 10.0, kTol);
  EXPECT_NEAR(a.ap_medium, a.ap, kTol);  // A is medium
  EXPECT_EQ(a.ap_large, -1.0);           // R is large, but a crowd region is no box to find
  EXPECT_EQ(a.ap_small, -1.0);
}

TEST(CocoBoxAp, OnlyCrowdGroundTruthIsUndefined) {
  CocoGroundTruth gt;
  gt.images = {{1, "a.png", 100, 100}};
  gt.annotations = {{1, 1, 1, {0, 0, 50, 50}, 2500, true}};
  gt.category_ids = {1};
  const CocoBoxAp a = evaluateCocoBoxes(gt, {{1, 1, {0, 0, 50, 50}, 0.9, ""}});
  EXPECT_EQ(a.ap, -1.0);
  EXPECT_EQ(a.ap50, -1.0);
  EXPECT_EQ(a.ap_medium, -1.0);
}

// One image, one box, `false_boxes` false detections scored above the true one.
CocoBoxAp oneTrueBoxBehind(int false_boxes) {
  CocoGroundTruth gt;
  gt.images = {{1, "a.png", 2000, 2000}};
  gt.annotations = {{1, 1, 1, {10, 10, 40, 40}, 1600, false}};
  gt.category_ids = {1};
  std::vector<CocoResult> results;
  for (int i = 0; i < false_boxes; ++i) results.push_back({1, 1, {100.0 + 15 * i, 500, 10, 10}, 0.99 - 0.001 * i, ""});
  results.push_back({1, 1, {10, 10, 40, 40}, 0.01, ""});
  return evaluateCocoBoxes(gt, results);
}

TEST(CocoBoxAp, OnlyTheBestHundredDetectionsOfAnImageCount) {
  // 99 false boxes first: the hit is the 100th, recall 1 at precision 1/100 at every point.
  EXPECT_NEAR(oneTrueBoxBehind(99).ap, 1.0, kTol);
  // 100 first: the hit is the 101st, cut.
  EXPECT_EQ(oneTrueBoxBehind(100).ap, 0.0);
}

TEST(CocoBoxAp, TheCutIsPerImageAndCategory) {
  CocoGroundTruth gt;
  gt.images = {{1, "a.png", 2000, 2000}, {2, "b.png", 2000, 2000}};
  gt.annotations = {{1, 1, 1, {10, 10, 40, 40}, 1600, false}, {2, 2, 1, {10, 10, 40, 40}, 1600, false}};
  gt.category_ids = {1};
  std::vector<CocoResult> results;
  for (int i = 0; i < 60; ++i) {  // 120 detections in all, 61 on each image
    results.push_back({1, 1, {100.0 + 15 * i, 500, 10, 10}, 0.5, ""});
    results.push_back({2, 1, {100.0 + 15 * i, 500, 10, 10}, 0.5, ""});
  }
  results.push_back({1, 1, {10, 10, 40, 40}, 0.9, ""});
  results.push_back({2, 1, {10, 10, 40, 40}, 0.9, ""});
  EXPECT_NEAR(evaluateCocoBoxes(gt, results).ap, 100.0, kTol);
}

TEST(CocoBoxAp, SizeRangesUseTheAreaFieldAndIncludeTheirBounds) {
  CocoGroundTruth gt;
  gt.images = {{1, "a.png", 640, 480}};
  // 40 x 40 box, but `area` 900 (as from a mask): small, not medium.
  gt.annotations = {{1, 1, 1, {0, 0, 40, 40}, 900, false}};
  gt.category_ids = {1};
  const std::vector<CocoResult> hit = {{1, 1, {0, 0, 40, 40}, 0.9, ""}};
  CocoBoxAp a = evaluateCocoBoxes(gt, hit);
  EXPECT_NEAR(a.ap_small, 100.0, kTol);
  EXPECT_EQ(a.ap_medium, -1.0);
  // Exactly 32^2: in both the small and the medium range, as in COCO ([0, 32^2], [32^2, 96^2]).
  gt.annotations[0].area = 32 * 32;
  a = evaluateCocoBoxes(gt, hit);
  EXPECT_NEAR(a.ap_small, 100.0, kTol);
  EXPECT_NEAR(a.ap_medium, 100.0, kTol);
  EXPECT_EQ(a.ap_large, -1.0);
}

TEST(CocoBoxAp, IoUThresholdsAreNumpysValues) {
  // A 10 x 10 box and the same box shifted by 10/19 px: IoU 0.9 in exact arithmetic, and in
  // doubles (as COCO computes it) 0.8999999999999999, which is numpy's 9th threshold exactly
  // (0.5 + 8 * (0.45 / 9)): a hit there, but not at a threshold written 0.9, nor at 0.95.
  CocoGroundTruth gt;
  gt.images = {{1, "a.png", 640, 480}};
  gt.annotations = {{1, 1, 1, {0, 0, 10, 10}, 100, false}};
  gt.category_ids = {1};
  const CocoBoxAp a = evaluateCocoBoxes(gt, {{1, 1, {10.0 / 19.0, 0, 10, 10}, 0.9, ""}});
  EXPECT_NEAR(a.ap, 90.0, kTol);  // 9 thresholds of 10
}

TEST(CocoBoxAp, CategoriesAreAveraged) {
  CocoGroundTruth gt;
  gt.images = {{1, "a.png", 640, 480}};
  gt.annotations = {{1, 1, 1, {0, 0, 40, 40}, 1600, false}, {2, 1, 2, {100, 100, 40, 40}, 1600, false}};
  gt.category_ids = {1, 2, 3};  // 3 has no box: undefined, left out of the mean
  // Category 1 found, category 2 found only under the wrong label (a false box of category 1).
  const CocoBoxAp a = evaluateCocoBoxes(gt, {{1, 1, {0, 0, 40, 40}, 0.9, ""}, {1, 1, {100, 100, 40, 40}, 0.8, ""}});
  EXPECT_NEAR(a.ap, 50.0, kTol);
}

TEST(CocoBoxAp, AResultOnAnImageNotInTheGroundTruthIsRefused) {
  CocoGroundTruth gt;
  gt.images = {{1, "a.png", 640, 480}};
  gt.category_ids = {1};
  EXPECT_THROW(evaluateCocoBoxes(gt, {{7, 1, {0, 0, 4, 4}, 0.5, ""}}), std::invalid_argument);
}

TEST(CocoBoxAp, RandomCaseEqualsTheReferenceScorer) {
  // tests/data/coco/make_random_case.py 7 random_gt.json random_pred.json: 12 images, two
  // categories, boxes of every size, an image past the 100-detection cut, tied scores. The
  // figures are ../shared/tools/coco_ap.py's on these files (to 6 decimals).
  const CocoBoxAp a = score("random_gt.json", "random_pred.json");
  EXPECT_NEAR(a.ap, 12.362092, 1e-5);
  EXPECT_NEAR(a.ap50, 20.981694, 1e-5);
  EXPECT_NEAR(a.ap75, 13.131310, 1e-5);
  EXPECT_NEAR(a.ap_small, 13.311673, 1e-5);
  EXPECT_NEAR(a.ap_medium, 14.764321, 1e-5);
  EXPECT_NEAR(a.ap_large, 12.188449, 1e-5);
}

// ---- the files ---------------------------------------------------------------------------------

TEST(CocoJson, ResultsRoundTrip) {
  const std::vector<CocoResult> written = {{3, 1, {1.5, 2.25, 30, 40.125}, 0.123456789012345, "a b.jpg"},
                                           {4, 2, {0, 0, 1, 1}, 1.0, ""}};
  const std::vector<CocoResult> read = parseCocoResults(cocoResultsJson(written), "mem");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].image_id, 3);
  EXPECT_EQ(read[0].bbox.y, 2.25);
  EXPECT_EQ(read[0].bbox.h, 40.125);
  EXPECT_EQ(read[0].score, 0.123456789012345);  // exactly: the shortest form that reads back
  EXPECT_EQ(read[0].file_name, "a b.jpg");
  EXPECT_EQ(read[1].category_id, 2);
  EXPECT_TRUE(read[1].file_name.empty());
  EXPECT_TRUE(parseCocoResults(cocoResultsJson({}), "mem").empty());
}

TEST(CocoJson, GroundTruthDefaultsAsTheReferenceScorerDoes) {
  const CocoGroundTruth gt = parseCocoGroundTruth(
      R"({"images": [{"id": 5, "file_name": "x.jpg"}],
          "annotations": [{"image_id": 5, "category_id": 1, "bbox": [0, 0, 10, 20]}]})",
      "mem");
  ASSERT_EQ(gt.annotations.size(), 1u);
  EXPECT_EQ(gt.annotations[0].area, 200.0);  // no area: w * h
  EXPECT_FALSE(gt.annotations[0].iscrowd);
  EXPECT_EQ(gt.category_ids, std::vector<std::int64_t>{1});  // no categories: the annotations'
}

void expectError(const std::string& text, const std::string& what) {
  try {
    parseCocoGroundTruth(text, "gt.json");
    ADD_FAILURE() << "no error for " << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(CocoJson, ErrorsNameTheFileAndTheField) {
  expectError("{", "gt.json: not JSON");
  expectError("[]", "gt.json: expected a COCO instances object");
  expectError(R"({"annotations": []})", "gt.json: missing 'images'");
  expectError(R"({"images": [{"id": 1}, {"id": 1}], "annotations": []})", "gt.json: images[1].id: image id 1 twice");
  expectError(R"({"images": [{"id": 1}], "annotations": [{"image_id": 1, "category_id": 1, "bbox": [0, 0, 1]}]})",
              "gt.json: annotations[0].bbox: expected 4 numbers");
  expectError(R"({"images": [{"id": 1}], "annotations": [{"image_id": 2, "category_id": 1, "bbox": [0, 0, 1, 1]}]})",
              "gt.json: annotations[0].image_id: image 2 is not in 'images'");
  expectError(R"({"images": [{"id": "a"}], "annotations": []})", "gt.json: images[0].id: expected a whole number");
  EXPECT_THROW(parseCocoResults(R"([{"image_id": 1, "category_id": 1, "bbox": [0, 0, 1, 1]}])", "p.json"),
               std::runtime_error);  // no score
}

}  // namespace
}  // namespace dronebee::experiments
