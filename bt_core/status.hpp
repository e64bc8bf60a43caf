#pragma once
#include <optional>
#include <string_view>

namespace dronebee::bt {

/// BT.CPP's five statuses. SKIPPED is returned to the parent while the node itself stays IDLE.
enum class NodeStatus : unsigned char { IDLE = 0, RUNNING = 1, SUCCESS = 2, FAILURE = 3, SKIPPED = 4 };

constexpr bool isCompleted(NodeStatus s) {
  return s == NodeStatus::SUCCESS || s == NodeStatus::FAILURE;
}
constexpr bool isActive(NodeStatus s) {
  return s != NodeStatus::IDLE && s != NodeStatus::SKIPPED;
}

std::string_view toString(NodeStatus s);
std::optional<NodeStatus> statusFromString(std::string_view text);

enum class NodeKind : unsigned char { Action, Condition, Control, Decorator, SubTree };
std::string_view toString(NodeKind k);

}  // namespace dronebee::bt
