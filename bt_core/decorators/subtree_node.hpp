#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// The instance of a <BehaviorTree> inside another: its child is the subtree's root, and its
/// blackboard is the subtree's own (see Blackboard for remapping).
class SubTreeNode final : public DecoratorNode {
 public:
  SubTreeNode(std::string name, NodeConfig config, std::string tree_id)
      : DecoratorNode(std::move(name), std::move(config)), tree_id_(std::move(tree_id)) {}
  static constexpr NodeKind kKind = NodeKind::SubTree;
  const std::string& subtreeId() const { return tree_id_; }
  /// The subtree's own blackboard (config().blackboard is the one of the enclosing tree).
  void setSubtreeBlackboard(Blackboard::Ptr bb) { subtree_blackboard_ = std::move(bb); }
  const Blackboard::Ptr& subtreeBlackboard() const { return subtree_blackboard_; }

 protected:
  NodeStatus tick() override {
    if (status() == NodeStatus::IDLE) setStatus(NodeStatus::RUNNING);
    const NodeStatus s = child_->executeTick();
    if (isCompleted(s)) resetChild();
    return s;
  }

 private:
  std::string tree_id_;
  Blackboard::Ptr subtree_blackboard_;
};

}  // namespace dronebee::bt
