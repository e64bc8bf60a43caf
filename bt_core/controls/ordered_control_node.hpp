#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// The shared logic of Sequence (kEnd = FAILURE) and Fallback (kEnd = SUCCESS): children are
/// ticked in order, resuming at a RUNNING one; a child returning kEnd resets the node and ends it
/// with kEnd; when every child returned the other result (or was skipped) the node returns it
/// (SKIPPED when all were skipped).
/// kAsync (AsyncSequence, AsyncFallback): a child that started and finished with the other result
/// in the same tick, with more children to go, makes the node return RUNNING and ask the tree for
/// an immediate re-tick, so reactive parents re-check their conditions between children.
template <NodeStatus kEnd, bool kAsync = false>
class OrderedControlNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override {
    constexpr NodeStatus kOther = kEnd == NodeStatus::FAILURE ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
    if (!isActive(status())) skipped_ = 0;
    setStatus(NodeStatus::RUNNING);
    const std::size_t n = children_.size();
    while (current_ < n) {
      const bool was_idle = children_[current_]->status() == NodeStatus::IDLE;
      const NodeStatus s = children_[current_]->executeTick();
      if (s == NodeStatus::RUNNING) return NodeStatus::RUNNING;
      if (s == kEnd) {
        resetChildren();
        current_ = 0;
        return kEnd;
      }
      if (s == NodeStatus::SKIPPED) ++skipped_;
      ++current_;
      if constexpr (kAsync) {
        if (s == kOther && was_idle && current_ < n) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
      }
    }
    const bool all_skipped = skipped_ == n;
    resetChildren();
    current_ = 0;
    skipped_ = 0;
    return all_skipped ? NodeStatus::SKIPPED : kOther;
  }
  void halt() override {
    current_ = 0;
    skipped_ = 0;
    ControlNode::halt();
  }

 private:
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace dronebee::bt
