#include "actions/detect_fruit.hpp"

#include <algorithm>

namespace dronebee::actions {

bt::PortsList DetectFruit::providedPorts() {
  return {bt::InputPort<double>("min_confidence", 0.5, "detector score threshold [0..1]").range(0.0, 1.0),
          bt::InputPort<double>("observe_time", 1.0, "time to observe before counting [s]").atLeast(0.0),
          bt::InputPort<int>("min_frames", 5, "RGB-D frames to process before counting"),
          bt::OutputPort<int>("count", "confirmed apples in the map that are not harvested yet"), timeoutPort(5.0)};
}

bt::NodeStatus DetectFruit::start() {
  const auto confidence = input<double>("min_confidence");
  const auto observe = input<double>("observe_time");
  const auto frames = input<int>("min_frames");
  if (!confidence || !observe || !frames) return bt::NodeStatus::FAILURE;
  observe_time_ = *observe;
  min_frames_ = *frames;
  srv().setMinConfidence(*confidence);
  srv().setMapping(true);
  frames_at_start_ = srv().perceptionStatus().frames;
  return bt::NodeStatus::RUNNING;
}

bt::NodeStatus DetectFruit::update() {
  if (elapsed() < observe_time_) return bt::NodeStatus::RUNNING;
  // Mapping restarts the frame count when it is switched on; either way count from the start.
  const long frames = srv().perceptionStatus().frames;
  const long seen = frames >= frames_at_start_ ? frames - frames_at_start_ : frames;
  if (seen < min_frames_) return bt::NodeStatus::RUNNING;
  const auto fruit = srv().instances();
  const auto left = std::count_if(fruit.begin(), fruit.end(), [](const services::FruitInstance& f) {
    return f.state == services::FruitState::kSeen || f.state == services::FruitState::kTargeted;
  });
  setOutput("count", static_cast<int>(left));
  return bt::NodeStatus::SUCCESS;
}

}  // namespace dronebee::actions
