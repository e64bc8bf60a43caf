#pragma once
// Watching a tree: every status change (stamped with the tick's clock reading), and the start and
// end of every tick. With no observer attached the engine pays one predictable branch per change.
#include <cstdint>

#include "bt_core/clock.hpp"
#include "bt_core/status.hpp"

namespace dronebee::bt {

class TreeNode;

struct StatusChange {
  Nanoseconds stamp;
  std::uint64_t tick;
  const TreeNode& node;  // uid(), path(), registrationId(), name()
  NodeStatus previous;
  NodeStatus current;
};

class TreeObserver {
 public:
  virtual ~TreeObserver() = default;
  virtual void onTickStart(std::uint64_t /*tick*/, Nanoseconds /*stamp*/) {}
  virtual void onStatusChange(const StatusChange& change) = 0;
  virtual void onTickEnd(std::uint64_t /*tick*/, Nanoseconds /*stamp*/, NodeStatus /*root*/) {}
};

}  // namespace dronebee::bt
