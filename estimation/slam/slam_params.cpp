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
  yaml.finish();
  return p;
}

}  // namespace dronebee::estimation::slam
