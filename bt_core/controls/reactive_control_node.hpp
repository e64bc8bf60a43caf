#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// The shared logic of ReactiveSequence (kEnd = FAILURE) and ReactiveFallback (kEnd = SUCCESS):
/// every tick, children are ticked from the first; a child returning kEnd ends the node with kEnd;
/// a RUNNING child makes the node RUNNING and halts all the others (so earlier guards are re-checked
/// next tick and at most one child is RUNNING); when every child returned the other result, the
/// node returns it (SKIPPED when all were skipped).
template <NodeStatus kEnd>
class ReactiveControlNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override {
    constexpr NodeStatus kOther = kEnd == NodeStatus::FAILURE ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
    setStatus(NodeStatus::RUNNING);
    bool all_skipped = true;
    const std::size_t n = children_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const NodeStatus s = children_[i]->executeTick();
      all_skipped &= s == NodeStatus::SKIPPED;
      if (s == NodeStatus::RUNNING) {
        for (std::size_t j = 0; j < n; ++j)
          if (j != i) haltChild(j);
        return NodeStatus::RUNNING;
      }
      if (s == kEnd) {
        resetChildren();
        return kEnd;
      }
      if (s == NodeStatus::SKIPPED) haltChild(i);
    }
    resetChildren();
    return all_skipped ? NodeStatus::SKIPPED : kOther;
  }
};

}  // namespace dronebee::bt
