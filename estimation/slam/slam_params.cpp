#include "estimation/slam/slam_params.hpp"

#include <stdexcept>

#include "config/yaml_reader.hpp"

namespace dronebee::estimation::slam {
namespace {

// One table of ranges for both the loader and validate(), so the two cannot disagree.
constexpr config::Bound kLevels = config::Bound::wholeIn(1, 8);
constexpr config::Bound kScale = config::Bound::aboveUpTo(1.0, 2.0);
constexpr config::Bound kThreshold = config::Bound::wholeIn(1, 254);
constexpr config::Bound kArc = config::Bound::wholeIn(1, 16);
constexpr config::Bound kTile = config::Bound::wholeIn(4, 256);
constexpr config::Bound kMaxFeatures = config::Bound::wholeIn(1, 100000);
constexpr config::Bound kRowBand = config::Bound::closed(0.0, 16.0);
constexpr config::Bound kDisparity = config::Bound::closed(0.0, 1024.0);
constexpr config::Bound kHamming = config::Bound::wholeIn(0, 256);
constexpr config::Bound kRatio = config::Bound::aboveUpTo(0.0, 1.0);
constexpr config::Bound kSadHalf = config::Bound::wholeIn(1, 15);
constexpr config::Bound kSadSearch = config::Bound::wholeIn(1, 32);
constexpr config::Bound kMadK = config::Bound::above(0.0);
constexpr config::Bound kRadius = config::Bound::aboveUpTo(0.0, 200.0);
constexpr config::Bound kMinInliers = config::Bound::wholeIn(3, 10000);
constexpr config::Bound kSigma = config::Bound::aboveUpTo(0.0, 10.0);
constexpr config::Bound kLocalKfs = config::Bound::wholeIn(1, 100);
constexpr config::Bound kSeconds = config::Bound::above(0.0);
constexpr config::Bound kFraction = config::Bound::aboveUpTo(0.0, 1.0);
constexpr config::Bound kCount = config::Bound::wholeIn(0, 100000);
constexpr config::Bound kBaselines = config::Bound::aboveUpTo(1.0, 1000.0);
constexpr config::Bound kIterations = config::Bound::wholeIn(1, 100);
constexpr config::Bound kObservers = config::Bound::wholeIn(1, 20);
constexpr config::Bound kNeighbours = config::Bound::wholeIn(0, 20);

void check(const char* key, double value, const config::Bound& bound) {
  const std::string why = bound.check(value);
  if (!why.empty()) throw std::invalid_argument(std::string("slam params: ") + key + ": " + why);
}

}  // namespace

void validate(const SlamParams& p) {
  const FrontEndParams& f = p.front_end;
  check("pyramid.levels", f.pyramid.levels, kLevels);
  check("pyramid.scale", f.pyramid.scale, kScale);
  check("fast.threshold", f.fast.threshold, kThreshold);
  check("fast.arc_min", f.fast.arc_min, kArc);
  check("fast.arc_max", f.fast.arc_max, kArc);
  if (f.fast.arc_max < f.fast.arc_min) throw std::invalid_argument("slam params: fast.arc_max: must be >= arc_min");
  check("culling.tile_size", f.culling.tile_size, kTile);
  check("culling.max_features", f.culling.max_features, kMaxFeatures);
  const StereoMatchParams& s = p.stereo;
  check("stereo.row_band", s.row_band, kRowBand);
  check("stereo.min_disparity", s.min_disparity, kDisparity);
  check("stereo.max_disparity", s.max_disparity, kDisparity);
  if (s.max_disparity <= s.min_disparity)
    throw std::invalid_argument("slam params: stereo.max_disparity: must be > min_disparity");
  check("stereo.max_hamming", s.max_hamming, kHamming);
  check("stereo.ratio", s.ratio, kRatio);
  check("stereo.sad_half_window", s.sad_half_window, kSadHalf);
  check("stereo.sad_search", s.sad_search, kSadSearch);
  check("stereo.mad_k", s.mad_k, kMadK);
  const TrackingParams& t = p.tracking;
  check("tracking.search_radius", t.search_radius, kRadius);
  check("tracking.refine_radius", t.refine_radius, kRadius);
  check("tracking.max_hamming", t.max_hamming, kHamming);
  check("tracking.ratio", t.ratio, kRatio);
  check("tracking.min_inliers", t.min_inliers, kMinInliers);
  check("tracking.pixel_sigma", t.pixel_sigma, kSigma);
  check("tracking.local_keyframes", t.local_keyframes, kLocalKfs);
  check("tracking.recently_lost_s", t.recently_lost_s, kSeconds);
  check("tracking.kf_ratio", t.kf_ratio, kFraction);
  check("tracking.kf_min_inliers", t.kf_min_inliers, kCount);
  check("tracking.kf_max_interval_s", t.kf_max_interval_s, kSeconds);
  check("tracking.max_depth_baselines", t.max_depth_baselines, kBaselines);
  const MappingParams& m = p.mapping;
  check("mapping.ba_window", m.ba_window, kLocalKfs);
  check("mapping.ba_iterations", m.ba_iterations, kIterations);
  check("mapping.min_found_ratio", m.min_found_ratio, kFraction);
  check("mapping.redundant_ratio", m.redundant_ratio, kFraction);
  check("mapping.redundant_observers", m.redundant_observers, kObservers);
  check("mapping.triangulation_neighbours", m.triangulation_neighbours, kNeighbours);
}

SlamParams loadSlamParams(const std::string& path) {
  const config::YamlReader yaml(path);
  SlamParams p;
  auto whole = [&](const char* key, int& value, const config::Bound& bound) {
    double v = value;
    yaml.readInRange(key, v, bound);
    value = static_cast<int>(v);
  };
  FrontEndParams& f = p.front_end;
  whole("pyramid.levels", f.pyramid.levels, kLevels);
  yaml.readInRange("pyramid.scale", f.pyramid.scale, kScale);
  whole("fast.threshold", f.fast.threshold, kThreshold);
  whole("fast.arc_min", f.fast.arc_min, kArc);
  whole("fast.arc_max", f.fast.arc_max, kArc);
  if (f.fast.arc_max < f.fast.arc_min) yaml.fail("fast.arc_max", yaml.find("fast.arc_max"), "must be >= arc_min");
  whole("culling.tile_size", f.culling.tile_size, kTile);
  whole("culling.max_features", f.culling.max_features, kMaxFeatures);
  StereoMatchParams& s = p.stereo;
  yaml.readInRange("stereo.row_band", s.row_band, kRowBand);
  yaml.readInRange("stereo.min_disparity", s.min_disparity, kDisparity);
  yaml.readInRange("stereo.max_disparity", s.max_disparity, kDisparity);
  if (s.max_disparity <= s.min_disparity)
    yaml.fail("stereo.max_disparity", yaml.find("stereo.max_disparity"), "must be > min_disparity");
  whole("stereo.max_hamming", s.max_hamming, kHamming);
  yaml.readInRange("stereo.ratio", s.ratio, kRatio);
  whole("stereo.sad_half_window", s.sad_half_window, kSadHalf);
  whole("stereo.sad_search", s.sad_search, kSadSearch);
  yaml.readInRange("stereo.mad_k", s.mad_k, kMadK);
  TrackingParams& t = p.tracking;
  yaml.readInRange("tracking.search_radius", t.search_radius, kRadius);
  yaml.readInRange("tracking.refine_radius", t.refine_radius, kRadius);
  whole("tracking.max_hamming", t.max_hamming, kHamming);
  yaml.readInRange("tracking.ratio", t.ratio, kRatio);
  whole("tracking.min_inliers", t.min_inliers, kMinInliers);
  yaml.readInRange("tracking.pixel_sigma", t.pixel_sigma, kSigma);
  whole("tracking.local_keyframes", t.local_keyframes, kLocalKfs);
  yaml.readInRange("tracking.recently_lost_s", t.recently_lost_s, kSeconds);
  yaml.readInRange("tracking.kf_ratio", t.kf_ratio, kFraction);
  whole("tracking.kf_min_inliers", t.kf_min_inliers, kCount);
  yaml.readInRange("tracking.kf_max_interval_s", t.kf_max_interval_s, kSeconds);
  yaml.readInRange("tracking.max_depth_baselines", t.max_depth_baselines, kBaselines);
  MappingParams& m = p.mapping;
  whole("mapping.ba_window", m.ba_window, kLocalKfs);
  whole("mapping.ba_iterations", m.ba_iterations, kIterations);
  yaml.readInRange("mapping.min_found_ratio", m.min_found_ratio, kFraction);
  yaml.readInRange("mapping.redundant_ratio", m.redundant_ratio, kFraction);
  whole("mapping.redundant_observers", m.redundant_observers, kObservers);
  whole("mapping.triangulation_neighbours", m.triangulation_neighbours, kNeighbours);
  yaml.finish();
  return p;
}

}  // namespace dronebee::estimation::slam
