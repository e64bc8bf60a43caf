#include "actions/hold_standoff.hpp"

#include <cmath>
#include <optional>

namespace dronebee::actions {

bt::PortsList HoldStandoff::providedPorts() {
  return {
      bt::InputPort<int>("target", "instance id of the apple"),
      bt::InputPort<double>("standoff", 0.20, "keep the jaw centre this far before the apple centre [m]").atLeast(0.0),
      bt::InputPort<double>("below", 0.0,
                            "keep the jaw centre this far below the apple centre, e.g. so that the camera sees "
                            "the apple past the jaw [m]")
          .finite(),
      bt::InputPort<double>("lead", 0.0,
                            "also extrapolate the apple this far ahead at its estimated velocity, for the lag of "
                            "its estimate [s]")
          .atLeast(0.0),
      bt::InputPort<double>("duration", 30.0, "hold this long, then succeed [s]").atLeast(0.0),
      bt::InputPort<double>("max_lost", 1.0, "fail when the apple has not been seen for this long [s]").atLeast(0.0),
      bt::OutputPort<int>("tracked", "instance id followed last (another when the map split the apple off)"),
      timeoutPort(120.0)};
}

bt::NodeStatus HoldStandoff::start() {
  const auto target = input<int>("target");
  const auto standoff = input<double>("standoff");
  const auto below = input<double>("below");
  const auto lead = input<double>("lead");
  const auto duration = input<double>("duration");
  const auto max_lost = input<double>("max_lost");
  if (!target || !standoff || !below || !lead || !duration || !max_lost) return bt::NodeStatus::FAILURE;
  target_ = *target;
  standoff_ = *standoff;
  below_ = *below;
  lead_ = *lead;
  duration_ = *duration;
  max_lost_ = *max_lost;
  last_stamp_ = -1;
  seen_stamp_ = -1;
  velocity_.setZero();
  if (!srv().track(target_)) return fail("target " + std::to_string(target_) + " is not in the map");
  yaw_ = services::yawOf(srv().estimate().state.pose.orientation);
  setOutput("tracked", target_);
  return update();
}

void HoldStandoff::updateVelocity(const Eigen::Vector3d& position, bt::Nanoseconds stamp) {
  if (last_stamp_ >= 0 && stamp > last_stamp_) {
    const double dt = bt::toSeconds(stamp - last_stamp_);
    if (dt <= kMaxSightingGap) {
      const Eigen::Vector3d v = (position - last_position_) / dt;
      velocity_ += (1.0 - std::exp(-dt / kVelocityFilterTau)) * (v - velocity_);
    } else {
      velocity_.setZero();  // too long unseen: the difference says little about the motion now
    }
  }
  if (stamp != last_stamp_) {
    last_stamp_ = stamp;
    last_position_ = position;
  }
}

bool HoldStandoff::reacquire(const Eigen::Vector3d& guess) {
  const bt::Nanoseconds fresh = now() - bt::fromSeconds(kReacquireAfter);
  std::optional<int> best;
  double best_d = kReacquireRadius;
  for (const services::FruitInstance& i : srv().instances()) {
    if (i.id == target_ || i.last_seen < fresh) continue;
    if (i.state != services::FruitState::kSeen && i.state != services::FruitState::kTargeted) continue;
    const double d = (i.position - guess).norm();
    if (d < best_d) {
      best_d = d;
      best = i.id;
    }
  }
  if (!best || !srv().track(*best)) return false;
  target_ = *best;
  last_stamp_ = -1;  // the next difference must not span two instances; the velocity carries on
  setOutput("tracked", target_);
  return true;
}

bt::NodeStatus HoldStandoff::update() {
  services::TargetEstimate apple = srv().target();
  // Stale, or gone from the map (merged into another instance, say): look for the apple where
  // the last sighting and its velocity put it now.
  const bool gone = apple.source == services::TargetSource::kNone;
  if ((gone || (apple.stamp >= 0 && bt::toSeconds(now() - apple.stamp) > kReacquireAfter)) && seen_stamp_ >= 0) {
    const Eigen::Vector3d guess = seen_position_ + velocity_ * bt::toSeconds(now() - seen_stamp_);
    if (reacquire(guess)) apple = srv().target();
  }
  if (apple.source != services::TargetSource::kNone && apple.stamp >= 0) {
    seen_position_ = apple.position;
    seen_stamp_ = apple.stamp;
  }
  const std::string id = std::to_string(target_);
  if (apple.source == services::TargetSource::kNone)
    return failSafe("target " + id + " lost: no track and no map estimate");
  // Seen when the estimate's stamp is recent: the track, or a detection the map fused (mapping
  // goes on while the track is lost); a stamp that stops advancing is an apple no longer seen.
  const double age = apple.stamp >= 0 ? bt::toSeconds(now() - apple.stamp) : 0.0;
  if (age > max_lost_)
    return failSafe("target " + id + " not seen for more than " + leaf_support::formatNumber(max_lost_) + " s");
  // Unseen for a while, the apple coasts at its last velocity (as the colour tracker's own
  // prediction does) until max_lost.
  updateVelocity(apple.position, apple.stamp);
  // The estimate is as old as its frame (and lags the apple by about `lead`): carry it to now at
  // the apple's velocity.
  const Eigen::Vector3d feed_forward = velocity_;
  const Eigen::Vector3d predicted = apple.position + velocity_ * (std::max(0.0, age) + lead_);
  if (elapsed() >= duration_) {
    makeSafe();
    return bt::NodeStatus::SUCCESS;
  }

  const Eigen::Vector3d heading(std::cos(yaw_), std::sin(yaw_), 0.0);
  const Eigen::Vector3d goal = predicted - standoff_ * heading - Eigen::Vector3d(0.0, 0.0, below_);
  const Eigen::Vector3d airframe = srv().geometry().airframeForJaw(goal, yaw_);
  services::FlightSetpoint sp;
  sp.x = {services::AxisMode::kPosition, airframe.x(), feed_forward.x(), 0.0};
  sp.y = {services::AxisMode::kPosition, airframe.y(), feed_forward.y(), 0.0};
  sp.z = {services::AxisMode::kPosition, airframe.z(), feed_forward.z(), 0.0};
  sp.yaw = services::AxisSetpoint::holdAt(yaw_);
  const services::FlightCommandResult r = srv().setSetpoint(sp);
  if (!r) return failSafe("standoff setpoint refused: " + r.reason);
  return bt::NodeStatus::RUNNING;
}

void HoldStandoff::makeSafe() {
  srv().holdPosition();
  srv().stopTracking();
}

}  // namespace dronebee::actions
