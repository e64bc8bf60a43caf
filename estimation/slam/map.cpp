#include "estimation/slam/map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dronebee::estimation::slam {

int Map::addKeyFrame(const Eigen::Isometry3d& T_cw, Frame frame) {
  KeyFrame kf;
  kf.id = static_cast<int>(keyframes_.size());
  kf.T_cw = T_cw;
  kf.frame = std::move(frame);
  kf.frame.points.assign(kf.frame.size(), -1);
  keyframes_.push_back(std::move(kf));
  return keyframes_.back().id;
}

int Map::addPoint(const Eigen::Vector3d& position, int kf, int feature) {
  MapPoint p;
  p.id = static_cast<int>(points_.size());
  p.position = position;
  p.first_keyframe = kf;
  const KeyFrame& k = keyFrame(kf);
  p.level = k.frame.features.features[static_cast<std::size_t>(feature)].level;
  p.distance = std::max(1e-6, (position - k.centre()).norm());
  p.descriptor = k.frame.features.descriptors[static_cast<std::size_t>(feature)];
  points_.push_back(p);
  addObservation(p.id, kf, feature);
  return p.id;
}

void Map::addObservation(int point, int kf, int feature) {
  KeyFrame& k = keyFrame(kf);
  int& slot = k.frame.points[static_cast<std::size_t>(feature)];
  if (slot == point) return;
  if (slot >= 0) eraseObservation(slot, kf);
  MapPoint& p = this->point(point);
  // One feature per keyframe: a point already seen elsewhere in this keyframe moves here.
  if (auto it = p.observations.find(kf); it != p.observations.end())
    k.frame.points[static_cast<std::size_t>(it->second)] = -1;
  p.observations[kf] = feature;
  slot = point;
}

void Map::eraseObservation(int point, int kf) {
  MapPoint& p = this->point(point);
  const auto it = p.observations.find(kf);
  if (it == p.observations.end()) return;
  keyFrame(kf).frame.points[static_cast<std::size_t>(it->second)] = -1;
  p.observations.erase(it);
  if (p.observations.empty()) p.bad = true;
}

void Map::erasePoint(int point) {
  MapPoint& p = this->point(point);
  for (const auto& [kf, feature] : p.observations) keyFrame(kf).frame.points[static_cast<std::size_t>(feature)] = -1;
  p.observations.clear();
  p.bad = true;
}

void Map::eraseKeyFrame(int kf) {
  KeyFrame& k = keyFrame(kf);
  for (const int p : k.frame.points)
    if (p >= 0) eraseObservation(p, kf);
  k.bad = true;
}

void Map::updateDescriptor(int point) {
  MapPoint& p = this->point(point);
  std::vector<const Descriptor*> ds;
  for (const auto& [kf, feature] : p.observations)
    ds.push_back(&keyFrame(kf).frame.features.descriptors[static_cast<std::size_t>(feature)]);
  if (ds.empty()) return;
  int best = 0, best_median = 1 << 30;
  std::vector<int> dist(ds.size());
  for (std::size_t i = 0; i < ds.size(); ++i) {
    for (std::size_t j = 0; j < ds.size(); ++j) dist[j] = hamming(*ds[i], *ds[j]);
    std::nth_element(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(dist.size() / 2), dist.end());
    const int median = dist[dist.size() / 2];
    if (median < best_median) {
      best_median = median;
      best = static_cast<int>(i);
    }
  }
  p.descriptor = *ds[static_cast<std::size_t>(best)];
}

std::vector<std::pair<int, int>> Map::covisible(int kf, int min_shared) const {
  std::map<int, int> shared;
  for (const int p : keyFrame(kf).frame.points) {
    if (p < 0 || point(p).bad) continue;
    for (const auto& [other, feature] : point(p).observations)
      if (other != kf && !keyFrame(other).bad) ++shared[other];
  }
  std::vector<std::pair<int, int>> out;
  for (const auto& [other, n] : shared)
    if (n >= min_shared) out.emplace_back(other, n);
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

std::vector<int> Map::pointsOf(int kf, int min_observations) const {
  std::vector<int> out;
  for (const int p : keyFrame(kf).frame.points)
    if (p >= 0 && !point(p).bad && static_cast<int>(point(p).observations.size()) >= min_observations) out.push_back(p);
  return out;
}

int Map::goodKeyFrameCount() const {
  return static_cast<int>(
      std::count_if(keyframes_.begin(), keyframes_.end(), [](const KeyFrame& k) { return !k.bad; }));
}

int Map::goodPointCount() const {
  return static_cast<int>(std::count_if(points_.begin(), points_.end(), [](const MapPoint& p) { return !p.bad; }));
}

void Map::clear() {
  keyframes_.clear();
  points_.clear();
}

}  // namespace dronebee::estimation::slam
