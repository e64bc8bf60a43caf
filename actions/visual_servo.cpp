#include "actions/visual_servo.hpp"

#include <algorithm>
#include <cmath>

#include "leaf_support/jaw_alignment.hpp"

namespace dronebee::actions {
namespace {
constexpr double kNearMargin = 0.02;  // m: a jaw this much beyond approach_distance counts as near
}  // namespace

bt::PortsList VisualServo::providedPorts() {
  return {
      bt::InputPort<int>("target", "instance id of the apple"),
      bt::InputPort<double>("standoff", 0.0, "stop the jaw this far before the apple centre [m]").atLeast(0.0),
      bt::InputPort<double>("approach_speed", 0.15, "largest forward (x) speed [m/s]").above(0.0),
      bt::InputPort<double>("tolerance", 0.02, "per-axis jaw position tolerance [m]").above(0.0),
      bt::InputPort<double>("stable_time", 0.3, "time the jaw stays within tolerance [s]").atLeast(0.0),
      bt::InputPort<double>("gain", kApproachGain, "x speed per metre of x error near the goal [1/s]").above(0.0),
      bt::InputPort<double>(
          "z_gain", 0.0,
          "climb rate per metre of z error [1/s], capped at approach_speed; 0: hold z with the position loop")
          .atLeast(0.0),
      bt::InputPort<double>("finger_reach", 0.04, "how far the fingers reach past the jaw centre [m]").atLeast(0.0),
      bt::InputPort<double>("tip_clearance", -1.0,
                            "keep the fingertips this far short of the apple's far side [m]; < 0: off")
          .finite(),
      bt::InputPort<double>("max_standoff", 0.025, "largest standoff tip_clearance may ask for [m]").atLeast(0.0),
      bt::InputPort<double>(
          "approach_distance", -1.0,
          "fly a straight line to this far short of the goal first, then servo [m]; < 0: servo all the way"),
      bt::InputPort<double>("replan_distance", 0.03, "re-plan that line when the target estimate moves this far [m]")
          .atLeast(0.0),
      bt::InputPort<double>("handover", 0.04, "servo once the airframe is this close to the line's end [m]")
          .atLeast(0.0),
      bt::InputPort<double>("handover_speed", 0.15, "... and slower than this [m/s]").above(0.0),
      timeoutPort(20.0)};
}

bt::NodeStatus VisualServo::start() {
  const auto target = input<int>("target");
  const auto standoff = input<double>("standoff");
  const auto speed = input<double>("approach_speed");
  const auto tolerance = input<double>("tolerance");
  const auto stable_time = input<double>("stable_time");
  const auto gain = input<double>("gain");
  const auto z_gain = input<double>("z_gain");
  const auto reach = input<double>("finger_reach");
  const auto clearance = input<double>("tip_clearance");
  const auto max_standoff = input<double>("max_standoff");
  const auto approach = input<double>("approach_distance");
  const auto replan = input<double>("replan_distance");
  const auto handover = input<double>("handover");
  const auto handover_speed = input<double>("handover_speed");
  if (!target || !standoff || !speed || !tolerance || !stable_time || !gain || !z_gain || !reach || !clearance ||
      !max_standoff || !approach || !replan || !handover || !handover_speed)
    return bt::NodeStatus::FAILURE;
  approach_distance_ = *approach;
  replan_distance_ = *replan;
  handover_ = *handover;
  handover_speed_ = *handover_speed;
  approaching_ = approach_distance_ >= 0.0;
  line_planned_ = false;
  gain_ = *gain;
  z_gain_ = *z_gain;
  finger_reach_ = *reach;
  tip_clearance_ = *clearance;
  max_standoff_ = *max_standoff;
  target_ = *target;
  standoff_ = *standoff;
  speed_ = *speed;
  tolerance_ = *tolerance;
  stable_time_ = *stable_time;
  within_since_ = -1;
  if (!srv().track(target_)) return fail("target " + std::to_string(target_) + " is not in the map");
  yaw_ = services::yawOf(srv().estimate().state.pose.orientation);
  return update();
}

bt::NodeStatus VisualServo::update() {
  const services::TargetEstimate apple = srv().target();
  if (apple.source == services::TargetSource::kNone)
    return failSafe("target " + std::to_string(target_) + " lost: no track and no map estimate");
  const services::VehicleState state = srv().estimate().state;
  const services::Pose& pose = state.pose;
  double standoff = standoff_;
  if (tip_clearance_ >= 0.0 && apple.radius > 0.0)
    standoff = std::max(standoff, std::min(max_standoff_, finger_reach_ + tip_clearance_ - apple.radius));
  const leaf_support::JawAlignment a = leaf_support::jawAlignment(srv().geometry(), pose, apple.position, standoff);

  if (approaching_) {
    const Eigen::Vector3d heading(std::cos(yaw_), std::sin(yaw_), 0.0);
    const Eigen::Vector3d pregrasp = a.airframe_goal - approach_distance_ * heading;
    // Already this close along the heading (a retry, say): the servo alone finishes the approach.
    const bool near = a.error.dot(heading) <= approach_distance_ + kNearMargin;
    // Hand over at rest: the servo's x runs in velocity mode, and the controller's bumpless
    // switch would carry the line's last reference speed into it (overshooting the apple by
    // centimetres when the vehicle, lagging the line, arrives still moving).
    const bool slow = state.velocity.norm() <= handover_speed_;
    if (slow && (near || (pose.position - pregrasp).norm() <= handover_)) {
      approaching_ = false;
    } else {
      if (!line_planned_ || (pregrasp - line_goal_).norm() > replan_distance_) {
        const services::FlightCommandResult r = srv().goTo(pregrasp, yaw_);
        if (!r) return failSafe("approach refused: " + r.reason);
        line_goal_ = pregrasp;
        line_planned_ = true;
      }
      return bt::NodeStatus::RUNNING;
    }
  }

  if (a.within(tolerance_)) {
    if (within_since_ < 0) within_since_ = now();
    if (bt::toSeconds(now() - within_since_) >= stable_time_) {
      makeSafe();  // hold the jaw at the apple, stop tracking
      return bt::NodeStatus::SUCCESS;
    }
  } else {
    within_since_ = -1;
  }

  services::FlightSetpoint sp;
  const double vx = std::clamp(gain_ * a.error.x(), -speed_, speed_);
  sp.x = services::AxisSetpoint::moveAt(vx);
  // Inside the slow-down zone the commanded speed falls as gain x error, i.e. at gain x speed:
  // feeding that deceleration forward keeps the vehicle (whose velocity loop lags ~0.4 s) on the
  // profile instead of overshooting the apple by centimetres, and brakes early and gently, so the
  // jaw 0.84 m ahead does not swing up as the vehicle pitches back at the last moment.
  // The profile's deceleration is gain x the speed the vehicle HAS (not the one asked for): a
  // vehicle that starts the servo at rest, near the goal, must not be braked away from it.
  if (std::abs(gain_ * a.error.x()) < speed_) {
    const double moving = state.velocity.x();
    const double on_profile = vx > 0.0 ? std::clamp(moving, 0.0, vx) : std::clamp(moving, vx, 0.0);
    sp.x.acceleration = -gain_ * on_profile;
  }
  sp.y = services::AxisSetpoint::holdAt(a.airframe_goal.y());
  // The position loop closes the last 2-4 cm of height that the approach line leaves (the
  // vertical loop trails a climbing line) at its gain of 1.5 /s, about 0.5 s per halving;
  // z_gain speeds that up for the servo alone.
  if (z_gain_ > 0.0) {
    sp.z = services::AxisSetpoint::moveAt(
        std::clamp(z_gain_ * (a.airframe_goal.z() - pose.position.z()), -speed_, speed_));
  } else {
    sp.z = services::AxisSetpoint::holdAt(a.airframe_goal.z());
  }
  sp.yaw = services::AxisSetpoint::holdAt(yaw_);
  const services::FlightCommandResult r = srv().setSetpoint(sp);
  if (!r) return failSafe("servo setpoint refused: " + r.reason);
  return bt::NodeStatus::RUNNING;
}

void VisualServo::makeSafe() {
  srv().holdPosition();
  srv().stopTracking();
}

}  // namespace dronebee::actions
