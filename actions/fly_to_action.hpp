#pragma once
// Base of the leaves that fly to one pose and wait there: Hover, Retreat, Deliver, ReturnToHover.
// start() asks goal() where to go (from the ports and the current estimate) and commands goTo();
// update() succeeds when the flight controller reports the setpoint reached (see
// services::SetpointTolerance) with the leaf's arrival tolerance. Halt and timeout hold position.
// A goal that needs the vehicle pose waits (RUNNING, holding position) while localization is not
// kOk: the SLAM-like pose drops out for a few hundred ms now and then (kStale), and failing then
// made the mission let go of a grasped apple wherever it was. A loss that lasts is the
// LocalizationHealthy guard's to handle (or the leaf's timeout).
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

  /// The current estimate's pose; nullopt (reason recorded, and the leaf told to wait) unless
  /// localization is kOk.
  std::optional<services::Pose> vehiclePose();
  /// Called once per activation when the goTo() has been commanded.
  virtual void commanded(const Goal&) {}

  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override;

 private:
  bt::NodeStatus command();

  Goal goal_;
  services::SetpointTolerance tolerance_;
  bool commanded_ = false;
  bool waiting_for_pose_ = false;
};

}  // namespace dronebee::actions
