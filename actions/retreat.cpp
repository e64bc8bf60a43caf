#include "actions/retreat.hpp"

#include <cmath>

namespace dronebee::actions {

bt::PortsList Retreat::providedPorts() {
  bt::PortsList ports{
      bt::InputPort<double>("distance", 0.30, "backward distance along -body x [m]").atLeast(0.0),
      bt::InputPort<double>("stuck_time", 2.5, "time after which a pull that has not moved fails [s]; 0: never")
          .atLeast(0.0),
      bt::InputPort<double>("stuck_distance", 0.02, "least airframe motion by stuck_time [m]").atLeast(0.0)};
  for (auto& p : flyToPorts(0.05, 10.0)) ports.push_back(std::move(p));
  return ports;
}

std::optional<FlyToAction::Goal> Retreat::goal() {
  const auto distance = input<double>("distance");
  const auto stuck_time = distance ? input<double>("stuck_time") : std::nullopt;
  const auto stuck_distance = stuck_time ? input<double>("stuck_distance") : std::nullopt;
  const auto pose = stuck_distance ? vehiclePose() : std::nullopt;
  if (!pose) return std::nullopt;
  pulling_ = false;
  stuck_time_ = *stuck_time;
  stuck_distance_ = *stuck_distance;
  from_ = pose->position;
  const double yaw = services::yawOf(pose->orientation);
  return Goal{pose->position - *distance * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0), yaw};
}

std::optional<services::SetpointTolerance> Retreat::arrival() {
  auto t = FlyToAction::arrival();
  if (t) t->velocity = 1e9;  // position only
  return t;
}

void Retreat::commanded(const Goal&) {
  pulled_at_ = now();
  pulling_ = true;
}

bt::NodeStatus Retreat::update() {
  const bt::NodeStatus s = FlyToAction::update();
  if (s != bt::NodeStatus::RUNNING || stuck_time_ <= 0.0 || !pulling_) return s;
  if (bt::toSeconds(now() - pulled_at_) < stuck_time_) return s;
  const services::LocalizationEstimate e = srv().estimate();
  if (e.health != services::LocalizationHealth::kOk) return s;  // cannot tell now; the timeout bounds it
  const double moved = (e.state.pose.position - from_).head<2>().norm();
  if (moved >= stuck_distance_) {
    stuck_time_ = 0.0;  // it moves: judged once
    return s;
  }
  return failSafe("held fast: moved " + leaf_support::formatNumber(moved) + " m in " +
                  leaf_support::formatNumber(bt::toSeconds(now() - pulled_at_)) +
                  " s of pulling (trellis wood in the jaw?)");
}

}  // namespace dronebee::actions
