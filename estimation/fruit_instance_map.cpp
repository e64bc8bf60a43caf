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

double seconds(services::Nanoseconds dt) { return static_cast<double>(dt) * 1e-9; }

// Only apples still hanging can be seen where they were: a grasped or delivered apple travels
// with the vehicle, and fusing sightings of it would drag the instance away.
bool associable(const FruitInstance& i) {
  return i.state == FruitState::kSeen || i.state == FruitState::kTargeted ||
         i.state == FruitState::kFailed;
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
      const double walk = params_.random_walk * params_.random_walk *
                          std::max(0.0, seconds(stamp - inst.last_seen));
      const Eigen::Matrix3d s = inst.covariance + obs.covariance + walk * Eigen::Matrix3d::Identity();
      const double m2 = d.dot(s.ldlt().solve(d));
      const bool near = dist < params_.gate_floor_radii * (obs.radius + inst.radius);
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
  for (std::size_t o = 0; o < observations.size(); ++o) {
    if (assigned[o] != -1 || !usable[o]) continue;
    const FruitObservation& obs = observations[o];
    FruitInstance inst;
    inst.id = next_id_++;
    inst.position = obs.position;
    inst.covariance = obs.covariance;
    inst.radius = obs.radius;
    inst.observations = 1;
    inst.first_seen = inst.last_seen = stamp;
    inst.confirmed = params_.confirm_observations <= 1;
    instances_.push_back(inst);
    assigned[o] = inst.id;
  }
  pruneUnconfirmed(stamp);
  mergeDuplicates();
  return assigned;
}

void FruitInstanceMap::fuse(FruitInstance& inst, const FruitObservation& obs,
                            services::Nanoseconds stamp) const {
  const double walk = params_.random_walk * params_.random_walk *
                      std::max(0.0, seconds(stamp - inst.last_seen));
  const Eigen::Matrix3d p = inst.covariance + walk * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d k = p * (p + obs.covariance).inverse();
  inst.position += k * (obs.position - inst.position);
  Eigen::Matrix3d pn = (Eigen::Matrix3d::Identity() - k) * p;
  pn = 0.5 * (pn + pn.transpose());
  const double floor2 = params_.min_sigma * params_.min_sigma;
  for (int a = 0; a < 3; ++a) pn(a, a) = std::max(pn(a, a), floor2);
  inst.covariance = pn;
  // Radius: running inverse-variance mean, each sighting weighted alike (their sigmas are similar
  // and a fused radius sigma is not kept).
  inst.radius += (obs.radius - inst.radius) / static_cast<double>(inst.observations + 1);
  ++inst.observations;
  inst.last_seen = stamp;
  if (inst.observations >= params_.confirm_observations) inst.confirmed = true;
}

void FruitInstanceMap::pruneUnconfirmed(services::Nanoseconds stamp) {
  const auto window = static_cast<services::Nanoseconds>(params_.confirm_window * 1e9);
  instances_.erase(std::remove_if(instances_.begin(), instances_.end(),
                                  [&](const FruitInstance& i) {
                                    return !i.confirmed && stamp - i.last_seen > window;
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
      const double limit = params_.merge_radii * (ia.radius + ib.radius);
      if (!ia.confirmed || !ib.confirmed || !associable(ia) || !associable(ib) ||
          (ia.position - ib.position).norm() >= limit) {
        ++b;
        continue;
      }
      const Eigen::Matrix3d k = ia.covariance * (ia.covariance + ib.covariance).inverse();
      ia.position += k * (ib.position - ia.position);
      ia.covariance = (Eigen::Matrix3d::Identity() - k) * ia.covariance;
      const double wa = ia.observations, wb = ib.observations;
      ia.radius = (wa * ia.radius + wb * ib.radius) / (wa + wb);
      ia.observations += ib.observations;
      ia.first_seen = std::min(ia.first_seen, ib.first_seen);
      ia.last_seen = std::max(ia.last_seen, ib.last_seen);
      instances_.erase(instances_.begin() + static_cast<std::ptrdiff_t>(b));
    }
  }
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
  for (const FruitInstance& i : instances_) next_id_ = std::max(next_id_, i.id + 1);
}

}  // namespace dronebee::estimation
