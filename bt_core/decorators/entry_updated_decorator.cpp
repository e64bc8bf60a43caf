#include "bt_core/decorators/entry_updated_decorator.hpp"

namespace dronebee::bt {

Entry& watchedEntry(const TreeNode& node) {
  const PortBinding* b = node.binding("entry");
  if (b->entry) return *b->entry;
  if (b->text.empty()) throw RuntimeError("port 'entry' names no blackboard entry");
  return node.blackboard()->declare(b->text, anyTypeInfo(), /*materialize=*/false);
}

EntryUpdatedDecorator::EntryUpdatedDecorator(std::string name, NodeConfig config, NodeStatus if_not_updated)
    : DecoratorNode(std::move(name), std::move(config)),
      entry_(&watchedEntry(*this)),
      if_not_updated_(if_not_updated) {}

NodeStatus EntryUpdatedDecorator::tick() {
  if (!child_running_) {
    // An entry without a value is one BT.CPP's getEntry() does not find: not updated.
    if (!entry_->hasValue() || entry_->sequence() == seen_) return if_not_updated_;
    seen_ = entry_->sequence();
  }
  const NodeStatus s = child_->executeTick();
  child_running_ = s == NodeStatus::RUNNING;
  if (isCompleted(s)) resetChild();
  return s;
}

}  // namespace dronebee::bt
