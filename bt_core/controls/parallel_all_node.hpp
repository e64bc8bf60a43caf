#pragma once
#include <vector>

#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Ticks all children until every one has finished; FAILURE if at least max_failures failed
/// (negative: relative to the number of children), else SUCCESS.
class ParallelAllNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() {
    return {InputPort<int>("max_failures", 1, "failures that make the node fail (negative: N+1+count)")};
  }
  static std::string checkLiterals(const std::vector<PortBinding>& ports, int children);

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::vector<bool> completed_;
  std::size_t done_ = 0;
  std::size_t failures_ = 0;
};

}  // namespace dronebee::bt
