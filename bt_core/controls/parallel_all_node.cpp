#include "bt_core/controls/parallel_all_node.hpp"

#include <string>

#include "bt_core/controls/parallel_node.hpp"

namespace dronebee::bt {

std::string ParallelAllNode::checkLiterals(const std::vector<PortBinding>& ports, int children) {
  return checkThreshold(ports, "max_failures", children);
}

NodeStatus ParallelAllNode::tick() {
  const std::size_t n = children_.size();
  const std::size_t threshold = resolveThreshold(getInput<int>("max_failures").value(), n);
  if (threshold > n)
    throw RuntimeError("ParallelAll: max_failures " + std::to_string(threshold) + " exceeds its " + std::to_string(n) +
                       " children");
  if (status() != NodeStatus::RUNNING || completed_.size() != n) {
    completed_.assign(n, false);
    done_ = 0;
    failures_ = 0;
  }
  setStatus(NodeStatus::RUNNING);
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (completed_[i]) continue;
    switch (children_[i]->executeTick()) {
      case NodeStatus::SUCCESS:
        completed_[i] = true;
        ++done_;
        break;
      case NodeStatus::FAILURE:
        completed_[i] = true;
        ++done_;
        ++failures_;
        break;
      case NodeStatus::SKIPPED:
        ++skipped;
        break;
      default:
        break;
    }
  }
  if (skipped == n) return NodeStatus::SKIPPED;
  if (skipped + done_ >= n) {
    const NodeStatus result = failures_ >= threshold ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
    completed_.clear();
    resetChildren();
    return result;
  }
  return NodeStatus::RUNNING;
}

void ParallelAllNode::halt() {
  completed_.clear();
  ControlNode::halt();
}

}  // namespace dronebee::bt
