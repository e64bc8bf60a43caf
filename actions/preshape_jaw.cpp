#include "actions/preshape_jaw.hpp"

#include <cmath>

namespace dronebee::actions {
namespace {
constexpr double kStrokeTolerance = 0.003;  // m: settled this close to the commanded stroke
}  // namespace

bt::PortsList PreshapeJaw::providedPorts() {
  return {bt::InputPort<int>("target", "instance id of the apple to fit"),
          bt::InputPort<double>("margin", 0.03, "fingertip circle radius beyond the apple's [m]").finite(),
          bt::InputPort<double>("min_distance", 0.15, "open fully instead when the jaw is this close to the apple [m]")
              .atLeast(0.0),
          timeoutPort(5.0)};
}

bt::NodeStatus PreshapeJaw::start() {
  const auto target = input<int>("target");
  const auto margin = target ? input<double>("margin") : std::nullopt;
  const auto min_distance = margin ? input<double>("min_distance") : std::nullopt;
  if (!min_distance) return bt::NodeStatus::FAILURE;
  if (*margin < 0.0) return fail("margin must not be negative");
  target_ = *target;
  min_distance_ = *min_distance;
  stroke_ = 0.0;  // fully open unless the map knows the apple's size
  const std::optional<services::FruitInstance> apple = srv().instance(*target);
  if (apple && apple->radius > 0.0 && !jawNear(*apple))
    stroke_ = srv().geometry().strokeForJawRadius(apple->radius + *margin);
  from_stroke_ = srv().gripperStatus().stroke;
  return GripperAction::start();
}

void PreshapeJaw::command() {
  srv().setStroke(stroke_);
}

bool PreshapeJaw::jawNear(const services::FruitInstance& apple) {
  const services::Pose pose = srv().estimate().state.pose;
  return (srv().geometry().jawInWorld(pose.position, pose.orientation) - apple.position).norm() <= min_distance_;
}

std::optional<bool> PreshapeJaw::settled(const services::GripperStatus& status, std::string& why) {
  const bool closing_to_fit = stroke_ > from_stroke_;
  // Still closing toward the fit and the jaw is at the apple already: open fully instead.
  if (closing_to_fit && std::abs(status.stroke - stroke_) > kStrokeTolerance) {
    const std::optional<services::FruitInstance> apple = srv().instance(target_);
    if (apple && jawNear(*apple)) {
      stroke_ = 0.0;
      command();
      return std::nullopt;
    }
  }
  const bool at_rest = status.state == services::GripState::kOpen || status.state == services::GripState::kPartlyOpen;
  if (!at_rest) return std::nullopt;
  if (std::abs(status.stroke - stroke_) <= kStrokeTolerance) return true;
  // Closing toward the fit and stopped short of it: the fingers met something (an apple, wood).
  // Fail at once, so that the vehicle stops and the caller opens the jaw, rather than flying on
  // with whatever was caught until the timeout.
  if (closing_to_fit && status.stroke < stroke_ - kStrokeTolerance) {
    why = "the jaw stopped at " + leaf_support::formatNumber(status.stroke) + " m closing to " +
          leaf_support::formatNumber(stroke_) + " m: something is between the fingers";
    return false;
  }
  return std::nullopt;
}

}  // namespace dronebee::actions
