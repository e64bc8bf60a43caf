#include "bt_core/actions/was_entry_updated_node.hpp"

#include "bt_core/decorators/entry_updated_decorator.hpp"

namespace dronebee::bt {

WasEntryUpdatedNode::WasEntryUpdatedNode(std::string name, NodeConfig config)
    : SyncActionNode(std::move(name), std::move(config)), entry_(&watchedEntry(*this)) {}

NodeStatus WasEntryUpdatedNode::tick() {
  // An entry without a value is one BT.CPP's getEntry() does not find: FAILURE.
  if (!entry_->hasValue()) return NodeStatus::FAILURE;
  const std::uint64_t previous = seen_;
  seen_ = entry_->sequence();
  return seen_ != previous ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace dronebee::bt
