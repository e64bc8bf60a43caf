#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Like Sequence, but a FAILURE does not restart it: the next tick resumes at the child that
/// failed. The memory survives halt(), as in BT.CPP; it is cleared only on SUCCESS.
class SequenceWithMemoryNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
  void halt() override { ControlNode::halt(); }

 private:
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace dronebee::bt
