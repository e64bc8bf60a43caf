#pragma once
// Stereo matching of two feature sets of a rectified pair (same rows, right image shifted left by
// the disparity). For each left feature:
//  1. candidates: right features within row_band rows (scaled by the left feature's level), on
//     the same level or one next to it, with disparity in [min_disparity, max_disparity];
//  2. the candidate with the smallest Hamming distance, if it is small enough and clearly better
//     than the runner-up (ratio test), and not claimed by a left feature that matches it better;
//  3. SAD refinement on the left feature's level: a window around the left corner slid along
//     the right row around the candidate; a parabola through the costs at the minimum and its two
//     neighbours gives the sub-pixel position (rejected if the minimum sits at the end of the
//     search, or the costs are flat);
//  4. robust rejection: matches whose SAD cost per pixel is far above the median (median +
//     mad_k * 1.4826 MAD, a robust sigma) are outliers (occlusions, repeated texture).
// Buffers are reused between calls (no allocation once warm).
#include <vector>

#include "estimation/slam/features.hpp"
#include "estimation/slam/image_pyramid.hpp"
#include "estimation/slam/slam_params.hpp"

namespace dronebee::estimation::slam {

struct StereoMatch {
  int left = -1, right = -1;  // feature indices
  float x_right = 0;          // refined right x, level-0 px
  float disparity = 0;        // x_left - x_right, level-0 px
  float cost = 0;             // SAD per window pixel at the minimum
  int hamming = 0;
};

/// Counts of what each step kept, for diagnostics and the bench.
struct StereoMatchStats {
  int candidates = 0;     // left features with at least one candidate
  int descriptor = 0;     // passed the Hamming and ratio tests (after uniqueness)
  int refined = 0;        // passed the SAD refinement
  int inliers = 0;        // passed the robust rejection
  float cost_median = 0;  // SAD per pixel
  float cost_threshold = 0;
};

class StereoMatcher {
 public:
  /// Throws std::invalid_argument for bad params.
  explicit StereoMatcher(const StereoMatchParams& params);

  /// Replaces `out` with the inlier matches, in left-feature order. The two pyramids are those
  /// the feature sets were extracted from (same sizes); throws std::invalid_argument otherwise.
  void match(const FeatureSet& left, const ImagePyramid& left_pyramid, const FeatureSet& right,
             const ImagePyramid& right_pyramid, std::vector<StereoMatch>& out);

  const StereoMatchStats& stats() const { return stats_; }

 private:
  /// Refines `m` by SAD at `level`; false when the minimum is not bracketed.
  bool refine(const ImagePyramid& lp, const ImagePyramid& rp, const Feature& lf, const Feature& rf,
              StereoMatch& m) const;
  StereoMatchParams params_;
  StereoMatchStats stats_;
  // Right features by row: CSR (row_start_[y] .. row_start_[y + 1] into by_row_).
  std::vector<int> row_start_, by_row_, row_fill_;
  std::vector<int> owner_;  // per right feature: the index into candidates_ that claims it, or -1
  std::vector<StereoMatch> candidates_;
  std::vector<float> costs_, deviations_;
};

/// Depth (m) of a disparity (px) on a rectified rig of focal length fx (px) and baseline (m).
inline double depthFromDisparity(double fx, double baseline, double disparity) {
  return fx * baseline / disparity;
}

}  // namespace dronebee::estimation::slam
