#include "estimation/slam/stereo_matcher.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace dronebee::estimation::slam {
namespace {

constexpr int kMaxSearch = 32;  // slam_params' bound on sad_search

/// The median of `v` (reordered in place); v is not empty.
float median(std::vector<float>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5f * (*mid + *std::max_element(v.begin(), mid));
}

}  // namespace

StereoMatcher::StereoMatcher(const StereoMatchParams& params) : params_(params) {
  SlamParams check;
  check.stereo = params;
  validate(check);
}

bool StereoMatcher::refine(const ImagePyramid& lp, const ImagePyramid& rp, const Feature& lf, const Feature& rf,
                           StereoMatch& m) const {
  const int l = lf.level, w = params_.sad_half_window, search = params_.sad_search;
  const ImageView left = lp.level(l), right = rp.level(l);
  const int xl = lf.level_x, yl = lf.level_y;
  // The candidate's x on the left feature's level (it may have been found on a neighbour level).
  const int xr = static_cast<int>(std::lround((rf.x + 0.5) / rp.scaleX(l) - 0.5));
  if (yl - w < 0 || yl + w >= left.height || xl - w < 0 || xl + w >= left.width || xr - search - w < 0 ||
      xr + search + w >= right.width)
    return false;
  std::array<int, 2 * kMaxSearch + 1> cost{};
  for (int k = -search; k <= search; ++k) {
    int sad = 0;
    for (int v = -w; v <= w; ++v) {
      const std::uint8_t* a = left.row(yl + v) + xl - w;
      const std::uint8_t* b = right.row(yl + v) + xr + k - w;
      for (int u = 0; u <= 2 * w; ++u) sad += std::abs(static_cast<int>(a[u]) - static_cast<int>(b[u]));
    }
    cost[static_cast<std::size_t>(k + search)] = sad;
  }
  const auto first = cost.begin(), last = cost.begin() + 2 * search + 1;
  const int best = static_cast<int>(std::min_element(first, last) - first);
  // A minimum at either end of the search is not bracketed: the true one may lie beyond.
  if (best == 0 || best == 2 * search) return false;
  const double cm = cost[static_cast<std::size_t>(best - 1)], c0 = cost[static_cast<std::size_t>(best)],
               cp = cost[static_cast<std::size_t>(best + 1)];
  const double curvature = cm - 2.0 * c0 + cp;
  if (curvature <= 0.0) return false;  // flat: no texture along the row
  const double delta = 0.5 * (cm - cp) / curvature;
  const double xr_level = xr + (best - search) + delta;
  m.x_right = static_cast<float>(rp.toLevel0X(l, xr_level));
  m.disparity = lf.x - m.x_right;
  m.cost = static_cast<float>(c0 / ((2 * w + 1) * (2 * w + 1)));
  return m.disparity >= params_.min_disparity && m.disparity <= params_.max_disparity;
}

void StereoMatcher::match(const FeatureSet& left, const ImagePyramid& lp, const FeatureSet& right,
                          const ImagePyramid& rp, std::vector<StereoMatch>& out) {
  out.clear();
  stats_ = StereoMatchStats{};
  if (lp.width(0) != rp.width(0) || lp.height(0) != rp.height(0) || lp.levels() != rp.levels())
    throw std::invalid_argument("stereo matcher: the left and right pyramids differ in size or levels");
  if (left.features.size() != left.descriptors.size() || right.features.size() != right.descriptors.size())
    throw std::invalid_argument("stereo matcher: a feature set has as many descriptors as features");
  const int height = lp.height(0);
  const auto n_right = right.features.size();
  // Right features bucketed by their (rounded) row.
  row_start_.assign(static_cast<std::size_t>(height) + 1, 0);
  auto rowOf = [&](float y) { return std::clamp(static_cast<int>(std::lround(y)), 0, height - 1); };
  for (const Feature& f : right.features) ++row_start_[static_cast<std::size_t>(rowOf(f.y)) + 1];
  for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) row_start_[y + 1] += row_start_[y];
  row_fill_.assign(row_start_.begin(), row_start_.end() - 1);
  by_row_.resize(n_right);
  for (std::size_t j = 0; j < n_right; ++j)
    by_row_[static_cast<std::size_t>(row_fill_[static_cast<std::size_t>(rowOf(right.features[j].y))]++)] =
        static_cast<int>(j);

  owner_.assign(n_right, -1);
  candidates_.clear();
  for (std::size_t i = 0; i < left.features.size(); ++i) {
    const Feature& lf = left.features[i];
    const double band = params_.row_band * lp.scaleY(lf.level);
    const int y0 = std::max(0, static_cast<int>(std::floor(lf.y - band)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(lf.y + band)));
    int best = INT_MAX, second = INT_MAX, best_j = -1;
    for (int k = row_start_[static_cast<std::size_t>(y0)]; k < row_start_[static_cast<std::size_t>(y1) + 1]; ++k) {
      const int j = by_row_[static_cast<std::size_t>(k)];
      const Feature& rf = right.features[static_cast<std::size_t>(j)];
      if (std::abs(rf.level - lf.level) > 1 || std::abs(rf.y - lf.y) > band) continue;
      const double d = lf.x - rf.x;
      if (d < params_.min_disparity - 1.0 || d > params_.max_disparity + 1.0) continue;  // refinement moves it
      const int h = hamming(left.descriptors[i], right.descriptors[static_cast<std::size_t>(j)]);
      if (h < best) {
        second = best;
        best = h;
        best_j = j;
      } else if (h < second) {
        second = h;
      }
    }
    if (best_j < 0) continue;
    ++stats_.candidates;
    if (best > params_.max_hamming) continue;
    if (second != INT_MAX && best > params_.ratio * second) continue;
    // One right feature, one left feature: the better descriptor match keeps it.
    int& owner = owner_[static_cast<std::size_t>(best_j)];
    if (owner >= 0) {
      StereoMatch& other = candidates_[static_cast<std::size_t>(owner)];
      if (other.hamming <= best) continue;
      other.left = -1;
    }
    owner = static_cast<int>(candidates_.size());
    StereoMatch m;
    m.left = static_cast<int>(i);
    m.right = best_j;
    m.hamming = best;
    candidates_.push_back(m);
  }

  costs_.clear();
  std::size_t kept = 0;
  for (StereoMatch& m : candidates_) {
    if (m.left < 0) continue;
    ++stats_.descriptor;
    if (!refine(lp, rp, left.features[static_cast<std::size_t>(m.left)],
                right.features[static_cast<std::size_t>(m.right)], m))
      continue;
    candidates_[kept++] = m;
    costs_.push_back(m.cost);
  }
  candidates_.resize(kept);
  stats_.refined = static_cast<int>(kept);
  if (kept == 0) return;
  deviations_.assign(costs_.begin(), costs_.end());
  const float med = median(deviations_);
  for (std::size_t k = 0; k < kept; ++k) deviations_[k] = std::abs(costs_[k] - med);
  const float mad = median(deviations_);
  // A floor under the spread: on a perfectly clean pair the MAD can be 0 and would reject half.
  const float threshold = med + static_cast<float>(params_.mad_k) * std::max(1.4826f * mad, 0.05f * med + 0.5f);
  stats_.cost_median = med;
  stats_.cost_threshold = threshold;
  for (const StereoMatch& m : candidates_)
    if (m.cost <= threshold) out.push_back(m);
  stats_.inliers = static_cast<int>(out.size());
}

}  // namespace dronebee::estimation::slam
