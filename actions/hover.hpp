#pragma once
#include "actions/fly_to_action.hpp"

namespace dronebee::actions {

/// Holds the current x, y and heading at `altitude` (world z) until the flight controller reports
/// every axis within `tolerance` for `stable_time`. Writes where it settled (the commanded
/// x;y;z;yaw) to `observation`, by default {observation_pose}: ReturnToHover reads it from there
/// to come back to the observation pose after each attempt. Halt or timeout holds position.
class Hover final : public LeafAction<Hover, FlyToAction> {
 public:
  static constexpr const char* kDescription = "hold position at an altitude until stable";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight | leaf_support::kNeedLocalization;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  std::optional<Goal> goal() override;
  std::optional<services::SetpointTolerance> arrival() override;
  void arrived(const Goal& goal) override;
};

}  // namespace dronebee::actions
