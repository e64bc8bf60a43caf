#pragma once
#include <vector>

#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Ticks all unfinished children each tick. SUCCESS once success_count children succeeded,
/// FAILURE once failure_count failed or success became impossible. Negative counts are relative
/// to the number of children (-1 = all). Defaults: success_count=-1, failure_count=1.
class ParallelNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() {
    return {InputPort<int>("success_count", -1, "children that must succeed (negative: N+1+count)"),
            InputPort<int>("failure_count", 1, "children whose failure fails the node (negative: N+1+count)")};
  }
  /// A literal threshold above the number of children, or below -(N+1), is a build error (BT.CPP
  /// throws for the first when ticked and clamps the second to 0).
  static std::string checkLiterals(const std::vector<PortBinding>& ports, int children);

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  void clear();
  std::vector<bool> completed_;
  std::size_t successes_ = 0;
  std::size_t failures_ = 0;
};

/// Resolves a BT.CPP-style threshold: negative values count from the number of children.
std::size_t resolveThreshold(int count, std::size_t children);
/// "" when a threshold port's literal resolves to 0..children, else why not (for checkLiterals).
std::string checkThreshold(const std::vector<PortBinding>& ports, const char* port, int children);

}  // namespace dronebee::bt
