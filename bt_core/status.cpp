#include "bt_core/status.hpp"

namespace dronebee::bt {

std::string_view toString(NodeStatus s) {
  switch (s) {
    case NodeStatus::IDLE:
      return "IDLE";
    case NodeStatus::RUNNING:
      return "RUNNING";
    case NodeStatus::SUCCESS:
      return "SUCCESS";
    case NodeStatus::FAILURE:
      return "FAILURE";
    case NodeStatus::SKIPPED:
      return "SKIPPED";
  }
  return "?";
}

std::optional<NodeStatus> statusFromString(std::string_view text) {
  for (auto s :
       {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS, NodeStatus::FAILURE, NodeStatus::SKIPPED}) {
    if (toString(s) == text) return s;
  }
  return std::nullopt;
}

std::string_view toString(NodeKind k) {
  switch (k) {
    case NodeKind::Action:
      return "Action";
    case NodeKind::Condition:
      return "Condition";
    case NodeKind::Control:
      return "Control";
    case NodeKind::Decorator:
      return "Decorator";
    case NodeKind::SubTree:
      return "SubTree";
  }
  return "?";
}

}  // namespace dronebee::bt
