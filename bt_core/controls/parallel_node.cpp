#include "bt_core/controls/parallel_node.hpp"

#include <string>

namespace dronebee::bt {

std::size_t resolveThreshold(int count, std::size_t children) {
  if (count >= 0) return static_cast<std::size_t>(count);
  const long v = static_cast<long>(children) + count + 1;
  return v < 0 ? 0 : static_cast<std::size_t>(v);
}

std::string checkThreshold(const std::vector<PortBinding>& ports, const char* port, int children) {
  const int* count = literalValue<int>(ports, port);
  if (!count) return "";
  if (*count > children || *count < -(children + 1))
    return std::string(port) + "=\"" + std::to_string(*count) + "\" does not fit its " + std::to_string(children) +
           " children: give 0 to " + std::to_string(children) + ", or -1 to -" + std::to_string(children + 1) +
           " to count from the number of children";
  return "";
}

std::string ParallelNode::checkLiterals(const std::vector<PortBinding>& ports, int children) {
  std::string why = checkThreshold(ports, "success_count", children);
  return why.empty() ? checkThreshold(ports, "failure_count", children) : why;
}

void ParallelNode::clear() {
  completed_.assign(children_.size(), false);
  successes_ = 0;
  failures_ = 0;
}

NodeStatus ParallelNode::tick() {
  const std::size_t n = children_.size();
  const int success_count = getInput<int>("success_count").value();
  const std::size_t need_success = resolveThreshold(success_count, n);
  const std::size_t need_failure = resolveThreshold(getInput<int>("failure_count").value(), n);
  if (need_success > n)
    throw RuntimeError("Parallel: success_count " + std::to_string(need_success) + " exceeds its " + std::to_string(n) +
                       " children; it can never succeed");
  if (need_failure > n)
    throw RuntimeError("Parallel: failure_count " + std::to_string(need_failure) + " exceeds its " + std::to_string(n) +
                       " children; it can never fail");
  if (status() != NodeStatus::RUNNING || completed_.size() != n) clear();
  setStatus(NodeStatus::RUNNING);
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!completed_[i]) {
      switch (children_[i]->executeTick()) {
        case NodeStatus::SKIPPED:
          ++skipped;
          break;
        case NodeStatus::SUCCESS:
          completed_[i] = true;
          ++successes_;
          break;
        case NodeStatus::FAILURE:
          completed_[i] = true;
          ++failures_;
          break;
        default:
          break;
      }
    }
    const bool succeeded = successes_ >= need_success || (success_count < 0 && successes_ + skipped >= need_success);
    if (succeeded) {
      clear();
      resetChildren();
      return NodeStatus::SUCCESS;
    }
    if (n - failures_ < need_success || failures_ >= need_failure) {
      clear();
      resetChildren();
      return NodeStatus::FAILURE;
    }
  }
  return skipped == n ? NodeStatus::SKIPPED : NodeStatus::RUNNING;
}

void ParallelNode::halt() {
  clear();
  ControlNode::halt();
}

}  // namespace dronebee::bt
