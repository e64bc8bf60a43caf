#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Children 1..N-1 are a "try" block ticked as a Sequence; the last child is the "catch" block.
/// SUCCESS when the try block succeeds (SKIPPED when all of it was skipped). When a try child
/// fails, the try block is reset and the catch child is ticked (in the same tick, and on the
/// following ones while RUNNING); once it completes the node returns FAILURE, whatever the catch
/// child returned. With catch_on_halt, halting the node during the try block runs the catch child
/// once as clean-up (halted again if it is still RUNNING). As BT.CPP's TryCatch; at least two
/// children (checked when the tree is built, BT.CPP checks at the first tick).
class TryCatchNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() {
    return {InputPort<bool>("catch_on_halt", false,
                            "If true, execute the catch child when the node is halted during the try-block")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  NodeStatus tickCatch();
  std::size_t current_ = 0;  // next try child
  std::size_t skipped_ = 0;
  bool in_catch_ = false;
};

}  // namespace dronebee::bt
