#pragma once
#include "actions/fly_to_action.hpp"

namespace dronebee::actions {

/// Flies the airframe to the delivery `spot` (x;y;z, world) keeping the current heading; with
/// `radius` > 0, to the nearest point of the horizontal disc of that radius around the spot (a
/// basket is wider than the arrival tolerance: the shorter flight saves time per fruit).
/// Arrived when within `tolerance` of that point and slower than `arrival_speed`: a released apple
/// keeps the vehicle's speed as it falls (0.25 m/s from 0.9 m drifts it 11 cm), so waiting for a
/// dead stop over a 0.4 m basket only costs time.
/// FAILURE when the spot is not three numbers. Halt or timeout holds position.
class Deliver final : public LeafAction<Deliver, FlyToAction> {
 public:
  static constexpr const char* kDescription = "fly to the delivery spot";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight | leaf_support::kNeedLocalization;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  std::optional<Goal> goal() override;
  std::optional<services::SetpointTolerance> arrival() override;
};

}  // namespace dronebee::actions
