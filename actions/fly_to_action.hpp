#pragma once
// Base of the leaves that fly to one pose and wait there: Hover, Retreat, Deliver, ReturnToHover.
// start() asks goal() where to go (from the ports and the current estimate) and commands goTo();
// update() succeeds when the flight controller reports the setpoint reached (see
// services::SetpointTolerance) with the leaf's arrival tolerance. Halt and timeout hold position.
#include <optional>
#include <string>

#include <Eigen/Core>

#include "actions/timed_action.hpp"

namespace dronebee::actions {

class FlyToAction : public TimedAction {
 public:
  using TimedAction::TimedAction;

  struct Goal {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world, airframe
    double yaw = 0.0;                                    // rad
  };

  /// `tolerance` (m) and `timeout` (s) ports with these defaults.
  static bt::PortsList flyToPorts(double tolerance, double timeout);

 protected:
  /// Where to go; nullopt (reason recorded with input() or reject()) to fail.
  virtual std::optional<Goal> goal() = 0;
  /// Reached means within the `tolerance` port, at once (hold_time 0) unless overridden.
  virtual std::optional<services::SetpointTolerance> arrival();
  /// Called once on success.
  virtual void arrived(const Goal&) {}

  /// The current estimate's pose; nullopt (reason recorded) unless localization is kOk.
  std::optional<services::Pose> vehiclePose();

  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override;

 private:
  Goal goal_;
  services::SetpointTolerance tolerance_;
};

}  // namespace dronebee::actions
