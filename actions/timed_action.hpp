#pragma once
// Base of the asynchronous harvesting leaves. A TimedAction never blocks: start() issues the
// commands on the first tick, update() watches the services on the following ones. Every timed
// action has a `timeout` port (s, measured with the tick clock, now()): when update() is still
// RUNNING at or after the deadline the action makes the vehicle safe and fails. A halt makes the
// vehicle safe too. What "safe" means is each leaf's makeSafe() (holdPosition() for motion,
// freezing the jaw for the gripper, carrying on descending for Land).
//
// Derived leaves inherit the constructor through LeafAction, which checks the services they
// declare in `static constexpr leaf_support::ServiceSet kServices` when the tree is built:
//   class TakeOff final : public LeafAction<TakeOff> { public: using LeafAction::LeafAction; ... };
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "bt_core/leaf_nodes.hpp"
#include "leaf_support/logged_services.hpp"

namespace dronebee::actions {

class TimedAction : public bt::StatefulActionNode {
 public:
  TimedAction(const std::string& name, bt::NodeConfig config, const services::MissionServices& services,
              leaf_support::ServiceSet needs);

  /// Why the last activation failed (empty after a success or while running).
  std::string failureReason() const override { return failure_; }

  /// The `timeout` port every timed action declares.
  static bt::PortInfo timeoutPort(double default_seconds);

 protected:
  /// First tick: read the ports, issue the commands. May finish at once.
  virtual bt::NodeStatus start() = 0;
  /// Every later tick while RUNNING.
  virtual bt::NodeStatus update() = 0;
  /// Leave the vehicle safe: on halt, on timeout, and from failSafe().
  virtual void makeSafe() = 0;

  /// The port's value, or nullopt with the reason recorded (failureReason()).
  template <class T>
  std::optional<T> input(std::string_view port) {
    auto v = getInput<T>(port);
    if (v) return *v;
    failure_ = v.error();
    return std::nullopt;
  }
  /// Records `why` (for a step that returns nullopt rather than a status).
  void reject(std::string why) { failure_ = std::move(why); }
  /// Records `why` and returns FAILURE.
  bt::NodeStatus fail(std::string why);
  /// makeSafe(), then fail(why).
  bt::NodeStatus failSafe(std::string why);
  leaf_support::LoggedServices& srv() { return services_; }
  /// Seconds since this activation started (tick clock).
  double elapsed() const;

 private:
  bt::NodeStatus onStart() final;
  bt::NodeStatus onRunning() final;
  void onHalted() final;

  leaf_support::LoggedServices services_;
  bt::Nanoseconds started_ = 0;
  double timeout_ = 0.0;
  std::string failure_;
};

/// Passes Derived::kServices to Base (TimedAction or one of its refinements).
template <class Derived, class Base = TimedAction>
class LeafAction : public Base {
 public:
  LeafAction(const std::string& name, bt::NodeConfig config, const services::MissionServices& services)
      : Base(name, std::move(config), services, Derived::kServices) {}
};

}  // namespace dronebee::actions
