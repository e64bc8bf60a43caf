#pragma once
// The fruit instance map's bookkeeping: world-frame apple instances built from per-frame 3-D
// observations. Each frame, observations are associated one-to-one with instances by a gated
// distance (Mahalanobis on the summed covariances, with a metric floor so that a map grown very
// sure of itself still recognises its own apple), fused by a Kalman update of a static point
// (plus a small random walk standing for sway and pose drift), and the rest start new instances.
// Instances never confirmed (too few sightings soon enough) are removed, and confirmed instances
// that come closer than two apples can physically be are merged. Occupancy and target selection
// live beside it (rig_occupancy.hpp, target_selection.hpp); fruit_map_service.hpp ties them up.
#include <map>
#include <optional>
#include <vector>

#include "services/fruit_map.hpp"

namespace dronebee::estimation {

struct FruitMapParams {
  double gate_chi2 = 16.27;         // Mahalanobis^2 gate, chi^2(3) at 99.9 %
  double gate_floor_radii = 0.6;    // always same apple when nearer than this x (r_a + r_b)
  double gate_max_distance = 0.15;  // m, never the same apple beyond this
  int confirm_observations = 3;     // sightings to be confirmed
  double confirm_window = 1.0;      // s, an unconfirmed instance unseen this long is removed
  /// m/sqrt(s), added to an instance's covariance between sightings: how fast the world-frame
  /// position the stack sees may wander, i.e. the pose source's drift (the SLAM-like sensor's
  /// 2 mm/sqrt(s)). Sway is not a walk: it swings about the rest position, and fusing it away is
  /// what the map is for; a large walk makes the map a short moving average of the last frames.
  double random_walk = 0.002;
  /// m, per axis, added to the gate (never to the fused covariance): the fused covariance knows
  /// nothing of the pose error shared by all sightings, so a sure instance must still gate its
  /// own apple.
  double min_sigma = 0.005;
  double min_apple_radius = 0.03;  // m, the smallest apple (paper: 3-6 cm); floors the radii above
  double robust_chi2 = 7.81;       // Mahalanobis^2 (chi^2(3) 95 %) beyond which a sighting is down-weighted
  double merge_radii = 0.9;        // confirmed instances nearer than this x (r_a + r_b) merge
  /// A sighting left without a partner in its frame joins (as another piece of the same apple,
  /// instead of starting an instance) an instance whose centre is nearer than this x its radius
  /// ...
  double inside_radii = 0.8;
  /// ... or, inside the Mahalanobis gate, when its radius is under this x the instance's.
  double piece_radii = 0.7;
};

class FruitInstanceMap {
 public:
  explicit FruitInstanceMap(FruitMapParams params = {});

  /// See services::FruitMap::update. Observations with a non-positive-definite covariance are
  /// rejected (id -1), never fused.
  std::vector<int> update(const std::vector<services::FruitObservation>& observations, services::Nanoseconds stamp);

  const std::vector<services::FruitInstance>& all() const { return instances_; }
  std::vector<services::FruitInstance> confirmed() const;
  std::optional<services::FruitInstance> find(int id) const;
  bool markState(int id, services::FruitState state);

  /// Replaces the contents (load); next_id continues after the largest id.
  void restore(std::vector<services::FruitInstance> instances);
  const FruitMapParams& params() const { return params_; }

 private:
  services::FruitInstance* findMutable(int id);
  void fuse(services::FruitInstance& inst, const services::FruitObservation& obs, services::Nanoseconds stamp);
  /// The instance `obs` is a further piece of (see FruitMapParams::inside_radii), or none.
  services::FruitInstance* pieceOf(const services::FruitObservation& obs);
  double atLeastAnApple(double radius) const;
  Eigen::Matrix3d robustGain(const Eigen::Matrix3d& p, Eigen::Matrix3d r, const Eigen::Vector3d& innovation) const;
  void pruneUnconfirmed(services::Nanoseconds stamp);
  void mergeDuplicates();

  FruitMapParams params_;
  std::vector<services::FruitInstance> instances_;
  std::map<int, double> radius_info_;  // id -> sum of 1 / radius_sigma^2 fused into its radius
  int next_id_ = 1;
};

}  // namespace dronebee::estimation
