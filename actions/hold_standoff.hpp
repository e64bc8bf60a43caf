#pragma once
#include <Eigen/Core>

#include "actions/timed_action.hpp"

namespace dronebee::actions {

/// Keeps the JAW centre `standoff` metres before apple `target` along the heading it started
/// with (and `below` metres lower than the apple centre: 0 holds it level), for `duration` seconds, while the apple
/// moves (the paper's servoing experiment: an apple on a stick moved in x, y and z in front of the hovering vehicle).
/// Every tick it reads the target from perception (the colour track, or the instance map's estimate, which mapping
/// keeps fusing from the detector while the track is lost), estimates the apple's velocity from successive sightings
/// (the estimate's stamp advancing; low-pass filtered), extrapolates the estimate to now over its age plus `lead` (the
/// lag of the instance map's static-point fusion behind a moving apple, which the leaf cannot see), and flies all three
/// axes in position mode to the airframe position that puts the jaw at the goal, with the apple's velocity as
/// feed-forward; yaw holds the starting heading. SUCCESS after `duration` (then it holds position). FAILURE when
/// perception cannot track the id, when the target is gone (no track and no map estimate), or
/// when the apple has not been seen (the estimate's stamp) for longer than `max_lost` (until then
/// it coasts at its last velocity): it holds position. An instance map built for hanging apples
/// may leave a moving apple behind (its sightings fall outside the gate and start a new
/// instance, which may later merge away): once the estimate is `kReacquireAfter` old, or gone,
/// the leaf follows the confirmed instance
/// seen since then nearest to where it predicts the apple, within `kReacquireRadius`, and writes
/// the id it follows to `tracked`. Every exit, halt and timeout
/// included, stops tracking; halt and timeout hold position.
class HoldStandoff final : public LeafAction<HoldStandoff> {
 public:
  static constexpr const char* kDescription =
      "keep the jaw a standoff before a moving tracked apple for a while: position in x, y, z "
      "with the apple's velocity fed forward";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight | leaf_support::kNeedLocalization |
                                                        leaf_support::kNeedPerception | leaf_support::kNeedFruitMap;
  /// Time constant of the low-pass on the apple's finite-difference velocity [s].
  static constexpr double kVelocityFilterTau = 0.3;
  /// Sightings further apart than this restart the velocity estimate [s] (at zero).
  static constexpr double kMaxSightingGap = 0.5;
  /// Estimate age after which another instance may take over [s], and how far from the
  /// predicted apple it may be [m].
  static constexpr double kReacquireAfter = 0.2;
  static constexpr double kReacquireRadius = 0.15;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override;

 private:
  void updateVelocity(const Eigen::Vector3d& position, bt::Nanoseconds stamp);
  /// Switches to the fresh instance nearest `guess`; false when there is none.
  bool reacquire(const Eigen::Vector3d& guess);

  int target_ = 0;
  double standoff_ = 0.0, below_ = 0.0, lead_ = 0.0, duration_ = 0.0, max_lost_ = 0.0;
  double yaw_ = 0.0;
  bt::Nanoseconds last_stamp_ = -1;
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  bt::Nanoseconds seen_stamp_ = -1;  // the last sighting, whichever instance it came from
  Eigen::Vector3d seen_position_ = Eigen::Vector3d::Zero();
};

}  // namespace dronebee::actions
