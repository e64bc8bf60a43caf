#include "estimation/slam/front_end.hpp"

#include <algorithm>
#include <stdexcept>

namespace dronebee::estimation::slam {

FrontEnd::FrontEnd(const FrontEndParams& params, int width, int height)
    : params_(params), pyramid_(params.pyramid, width, height), fast_(params.fast) {
  if (params.culling.tile_size < 2) throw std::invalid_argument("front end: tile_size must be >= 2");
  if (params.culling.max_features < 1) throw std::invalid_argument("front end: max_features must be >= 1");
  const auto levels = static_cast<std::size_t>(pyramid_.levels());
  raw_.resize(levels);
  culled_.resize(levels);
  for (std::size_t l = 0; l < levels; ++l) {
    const int w = pyramid_.width(static_cast<int>(l)), h = pyramid_.height(static_cast<int>(l));
    // A textured level gives a corner every few dozen pixels; more than this grows the list once.
    raw_[l].reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) / 8);
    const int tile = tileSizeAt(params.culling.tile_size, pyramid_.scaleX(static_cast<int>(l)));
    culled_[l].reserve(static_cast<std::size_t>(((w + tile - 1) / tile) * ((h + tile - 1) / tile)));
  }
  const int t = params.culling.tile_size;
  const std::size_t tiles0 = static_cast<std::size_t>(((width + t - 1) / t) * ((height + t - 1) / t));
  tile_scratch_.reserve(std::max(tiles0, culled_[0].capacity()));
  kept_.reserve(tiles0);
  const std::size_t budget = std::min(tiles0, static_cast<std::size_t>(params.culling.max_features));
  features_.features.reserve(budget);
  features_.descriptors.reserve(budget);
}

const FeatureSet& FrontEnd::extract(const ImageView& image) {
  buildPyramid(image);
  detectCorners();
  describeCorners();
  return features_;
}

void FrontEnd::buildPyramid(const ImageView& image) {
  pyramid_.build(image);
}

void FrontEnd::detectCorners() {
  for (int l = 0; l < pyramid_.levels(); ++l) {
    const auto i = static_cast<std::size_t>(l);
    fast_.detect(pyramid_.level(l), OrbDescriptor::kBorder, raw_[i]);
    cullToTiles(raw_[i], pyramid_.width(l), pyramid_.height(l),
                tileSizeAt(params_.culling.tile_size, pyramid_.scaleX(l)), tile_scratch_, culled_[i]);
  }
  aggregateLevels(culled_, pyramid_, params_.culling.tile_size, tile_scratch_, kept_);
  const auto budget = static_cast<std::size_t>(params_.culling.max_features);
  if (kept_.size() > budget) {
    // The strongest survive (ties: the earlier tile), then back to tile order.
    auto stronger = [](const LevelCorner& a, const LevelCorner& b) {
      return a.corner.score != b.corner.score ? a.corner.score > b.corner.score : a.tile0 < b.tile0;
    };
    std::nth_element(kept_.begin(), kept_.begin() + static_cast<std::ptrdiff_t>(budget), kept_.end(), stronger);
    kept_.resize(budget);
    std::sort(kept_.begin(), kept_.end(), [](const LevelCorner& a, const LevelCorner& b) { return a.tile0 < b.tile0; });
  }
}

void FrontEnd::describeCorners() {
  features_.clear();
  for (const LevelCorner& k : kept_) {
    Feature f;
    f.level = k.level;
    f.level_x = k.corner.x;
    f.level_y = k.corner.y;
    f.x = static_cast<float>(pyramid_.toLevel0X(k.level, k.corner.x));
    f.y = static_cast<float>(pyramid_.toLevel0Y(k.level, k.corner.y));
    f.score = k.corner.score;
    f.angle = orb_.orientation(pyramid_.level(k.level), k.corner.x, k.corner.y);
    features_.features.push_back(f);
    features_.descriptors.emplace_back();
    orb_.describe(pyramid_.blurred(k.level), k.corner.x, k.corner.y, f.angle, features_.descriptors.back());
  }
}

}  // namespace dronebee::estimation::slam
