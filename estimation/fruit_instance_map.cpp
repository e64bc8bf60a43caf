#include "estimation/fruit_instance_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <Eigen/Cholesky>

namespace dronebee::estimation {

using services::FruitInstance;
using services::FruitObservation;
using services::FruitState;

namespace {

bool positiveDefinite(const Eigen::Matrix3d& m) {
  if (!m.allFinite()) return false;
  Eigen::LLT<Eigen::Matrix3d> llt(m);
  return llt.info() == Eigen::Success;
}

double seconds(services::Nanoseconds dt) {
  return static_cast<double>(dt) * 1e-9;
}

// Only apples still hanging can be seen where they were: a grasped or delivered apple travels
// with the vehicle, and fusing sightings of it would drag the instance away.
bool associable(const FruitInstance& i) {
  return i.state == FruitState::kSeen || i.state == FruitState::kTargeted || i.state == FruitState::kFailed;
}

constexpr double kRestoredRadiusSigma = 0.002;  // m

double radiusWeight(const FruitObservation& o) {
  const double s = std::max(o.radius_sigma, 1e-4);
  return 1.0 / (s * s);
}

}  // namespace

FruitInstanceMap::FruitInstanceMap(FruitMapParams params) : params_(params) {}

std::vector<int> FruitInstanceMap::update(const std::vector<FruitObservation>& observations,
                                          services::Nanoseconds stamp) {
  std::vector<int> assigned(observations.size(), -1);
  // Candidate pairs (cost, observation, instance) inside the gate; greedy one-to-one assignment by
  // cost, because two detections in one frame are two apples.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  std::vector<bool> usable(observations.size(), false);
  for (std::size_t o = 0; o < observations.size(); ++o) {
    const FruitObservation& obs = observations[o];
    usable[o] = obs.position.allFinite() && positiveDefinite(obs.covariance) && obs.radius >= 0;
    if (!usable[o]) continue;
    for (std::size_t i = 0; i < instances_.size(); ++i) {
      const FruitInstance& inst = instances_[i];
      if (!associable(inst)) continue;
      const Eigen::Vector3d d = obs.position - inst.position;
      const double dist = d.norm();
      if (dist > params_.gate_max_distance) continue;
      const double walk = params_.random_walk * params_.random_walk * std::max(0.0, seconds(stamp - inst.last_seen));
      // The floor keeps a very sure instance recognising its own apple (the fused covariance
      // knows nothing of the pose error shared by all its sightings).
      const double floor2 = params_.min_sigma * params_.min_sigma;
      const Eigen::Matrix3d s = inst.covariance + obs.covariance + (walk + floor2) * Eigen::Matrix3d::Identity();
      const double m2 = d.dot(s.ldlt().solve(d));
      const bool near = dist < params_.gate_floor_radii * (atLeastAnApple(obs.radius) + atLeastAnApple(inst.radius));
      if (m2 > params_.gate_chi2 && !near) continue;
      // Inside the metric floor, rank by distance alone so a very sure instance is not outbid.
      pairs.emplace_back(near ? std::min(m2, dist * 1e-3) : m2, o, i);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> inst_taken(instances_.size(), false);
  for (const auto& [cost, o, i] : pairs) {
    (void)cost;
    if (assigned[o] != -1 || inst_taken[i]) continue;
    fuse(instances_[i], observations[o], stamp);
    assigned[o] = instances_[i].id;
    inst_taken[i] = true;
  }
  // A sighting left over is another piece of an apple already seen in this frame or before (a
  // leaf split it into two blobs) when its centre lies well inside that instance's sphere (no
  // other apple's centre, nor any piece of it, can be there: apples do not overlap), or when it
  // is a piece, smaller than the instance, inside the gate (its covariance says how far a piece
  // can be off). The rest start instances, the biggest first, so that the pieces of an apple
  // first seen in this frame join the instance its biggest piece starts.
  std::vector<std::size_t> left;
  for (std::size_t o = 0; o < observations.size(); ++o) {
    if (assigned[o] == -1 && usable[o]) left.push_back(o);
  }
  std::stable_sort(left.begin(), left.end(),
                   [&](std::size_t a, std::size_t b) { return observations[a].radius > observations[b].radius; });
  for (const std::size_t o : left) {
    const FruitObservation& obs = observations[o];
    if (FruitInstance* whole = pieceOf(obs)) {
      fuse(*whole, obs, stamp);
      assigned[o] = whole->id;
      continue;
    }
    FruitInstance inst;
    inst.id = next_id_++;
    inst.position = obs.position;
    inst.covariance = obs.covariance;
    inst.radius = obs.radius;
    inst.observations = 1;
    inst.first_seen = inst.last_seen = stamp;
    inst.confirmed = params_.confirm_observations <= 1;
    radius_info_[inst.id] = radiusWeight(obs);
    instances_.push_back(inst);
    assigned[o] = inst.id;
  }
  pruneUnconfirmed(stamp);
  mergeDuplicates();
  return assigned;
}

FruitInstance* FruitInstanceMap::pieceOf(const FruitObservation& obs) {
  FruitInstance* best = nullptr;
  double best_dist = std::numeric_limits<double>::infinity();
  for (FruitInstance& inst : instances_) {
    if (!associable(inst)) continue;
    const Eigen::Vector3d d = obs.position - inst.position;
    const double dist = d.norm();
    bool piece = dist < params_.inside_radii * atLeastAnApple(inst.radius);
    if (!piece && obs.radius < params_.piece_radii * atLeastAnApple(inst.radius) && dist < params_.gate_max_distance) {
      const Eigen::Matrix3d s =
          inst.covariance + obs.covariance + params_.min_sigma * params_.min_sigma * Eigen::Matrix3d::Identity();
      piece = d.dot(s.ldlt().solve(d)) < params_.gate_chi2;
    }
    if (piece && dist < best_dist) {
      best = &inst;
      best_dist = dist;
    }
  }
  return best;
}

void FruitInstanceMap::fuse(FruitInstance& inst, const FruitObservation& obs, services::Nanoseconds stamp) {
  const double walk = params_.random_walk * params_.random_walk * std::max(0.0, seconds(stamp - inst.last_seen));
  const Eigen::Matrix3d p = inst.covariance + walk * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d innovation = obs.position - inst.position;
  const Eigen::Matrix3d k = robustGain(p, obs.covariance, innovation);
  inst.position += k * innovation;
  Eigen::Matrix3d pn = (Eigen::Matrix3d::Identity() - k) * p;
  inst.covariance = 0.5 * (pn + pn.transpose());
  // Radius: inverse-variance mean, so that pieces of a partly hidden apple (whose radius_sigma
  // says they are only a lower bound) do not shrink it.
  double& info = radius_info_[inst.id];
  const double w = radiusWeight(obs);
  inst.radius = (info * inst.radius + w * obs.radius) / (info + w);
  info += w;
  ++inst.observations;
  inst.last_seen = stamp;
  if (inst.observations >= params_.confirm_observations) inst.confirmed = true;
}

void FruitInstanceMap::pruneUnconfirmed(services::Nanoseconds stamp) {
  const auto window = static_cast<services::Nanoseconds>(params_.confirm_window * 1e9);
  instances_.erase(std::remove_if(instances_.begin(), instances_.end(),
                                  [&](const FruitInstance& i) {
                                    const bool drop = !i.confirmed && stamp - i.last_seen > window;
                                    if (drop) radius_info_.erase(i.id);
                                    return drop;
                                  }),
                   instances_.end());
}

void FruitInstanceMap::mergeDuplicates() {
  // Two confirmed instances nearer than two touching apples are one apple that was split (e.g.
  // seen first from far with a biased depth). Keep the older id, fuse the two estimates.
  for (std::size_t a = 0; a < instances_.size(); ++a) {
    for (std::size_t b = a + 1; b < instances_.size();) {
      FruitInstance& ia = instances_[a];
      const FruitInstance& ib = instances_[b];
      const double limit = params_.merge_radii * (atLeastAnApple(ia.radius) + atLeastAnApple(ib.radius));
      if (!ia.confirmed || !ib.confirmed || !associable(ia) || !associable(ib) ||
          (ia.position - ib.position).norm() >= limit) {
        ++b;
        continue;
      }
      // Robustly, as a sighting: a short track of biased views must not pull a well-seen apple.
      const Eigen::Matrix3d k = robustGain(ia.covariance, ib.covariance, ib.position - ia.position);
      ia.position += k * (ib.position - ia.position);
      const Eigen::Matrix3d pn = (Eigen::Matrix3d::Identity() - k) * ia.covariance;
      ia.covariance = 0.5 * (pn + pn.transpose());
      const double wa = radius_info_[ia.id], wb = radius_info_[ib.id];
      ia.radius = (wa * ia.radius + wb * ib.radius) / (wa + wb);
      radius_info_[ia.id] = wa + wb;
      radius_info_.erase(ib.id);
      ia.observations += ib.observations;
      ia.first_seen = std::min(ia.first_seen, ib.first_seen);
      ia.last_seen = std::max(ia.last_seen, ib.last_seen);
      instances_.erase(instances_.begin() + static_cast<std::ptrdiff_t>(b));
    }
  }
}

double FruitInstanceMap::atLeastAnApple(double radius) const {
  // Radii fused from pieces of a hidden apple are too small; no apple is smaller than this, so
  // the distances that tell two apples apart are never shorter than two of the smallest.
  return std::max(radius, params_.min_apple_radius);
}

Eigen::Matrix3d FruitInstanceMap::robustGain(const Eigen::Matrix3d& p, Eigen::Matrix3d r,
                                             const Eigen::Vector3d& innovation) const {
  // Robust weighting: a sighting far outside what the two covariances allow (a partly hidden
  // apple whose disc is a poor guess, a box grown over a neighbour) counts with its covariance
  // inflated until it sits on the robust threshold (Huber), so a run of them cannot drag the
  // instance while a genuinely moved apple still pulls it along.
  const double floor2 = params_.min_sigma * params_.min_sigma;
  const Eigen::Matrix3d s = p + r + floor2 * Eigen::Matrix3d::Identity();
  const double m2 = innovation.dot(s.ldlt().solve(innovation));
  if (m2 > params_.robust_chi2) r *= m2 / params_.robust_chi2;
  return p * (p + r).inverse();
}

std::vector<FruitInstance> FruitInstanceMap::confirmed() const {
  std::vector<FruitInstance> out;
  for (const FruitInstance& i : instances_) {
    if (i.confirmed) out.push_back(i);
  }
  return out;
}

std::optional<FruitInstance> FruitInstanceMap::find(int id) const {
  for (const FruitInstance& i : instances_) {
    if (i.id == id) return i;
  }
  return std::nullopt;
}

FruitInstance* FruitInstanceMap::findMutable(int id) {
  for (FruitInstance& i : instances_) {
    if (i.id == id) return &i;
  }
  return nullptr;
}

bool FruitInstanceMap::markState(int id, FruitState state) {
  FruitInstance* i = findMutable(id);
  if (!i) return false;
  i->state = state;
  return true;
}

void FruitInstanceMap::restore(std::vector<FruitInstance> instances) {
  instances_ = std::move(instances);
  next_id_ = 1;
  radius_info_.clear();
  for (const FruitInstance& i : instances_) {
    next_id_ = std::max(next_id_, i.id + 1);
    // A saved map keeps no radius sigma: each sighting counts as a whole apple's.
    radius_info_[i.id] = std::max(1, i.observations) / (kRestoredRadiusSigma * kRestoredRadiusSigma);
  }
}

}  // namespace dronebee::estimation
