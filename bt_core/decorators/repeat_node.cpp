#include "bt_core/decorators/repeat_node.hpp"

namespace dronebee::bt {

NodeStatus CountedLoopNode::loop(int limit, NodeStatus again) {
  setStatus(NodeStatus::RUNNING);
  int runs_this_tick = 0;
  while (limit < 0 || count_ < limit) {
    if (runs_this_tick++ == kMaxCyclesPerTick) return NodeStatus::RUNNING;  // the rest at the next tick
    const NodeStatus s = child_->executeTick();
    if (s == NodeStatus::RUNNING) return NodeStatus::RUNNING;
    if (s == NodeStatus::SKIPPED) return NodeStatus::SKIPPED;  // the child stayed IDLE
    resetChild();
    if (s != again) {
      count_ = 0;
      return s;
    }
    if (limit < 0) return NodeStatus::RUNNING;  // one run per tick when forever
    ++count_;
  }
  count_ = 0;
  return again;
}

}  // namespace dronebee::bt
