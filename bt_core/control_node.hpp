#pragma once
#include <vector>

#include "bt_core/tree_node.hpp"

namespace dronebee::bt {

/// A node with one or more children. halt() halts running children and leaves all of them IDLE;
/// subclasses that keep an index or counters reset them in their own halt().
class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  static constexpr NodeKind kKind = NodeKind::Control;

  void addChild(TreeNode* child) { children_.push_back(child); }
  std::size_t childrenCount() const { return children_.size(); }
  std::vector<TreeNode*> children() const override { return children_; }
  ControlNode* asControl() final { return this; }

 protected:
  void halt() override { resetChildren(); }
  /// Halts the child if it is running, then sets it IDLE.
  void haltChild(std::size_t i) { children_[i]->haltNode(); }
  void resetChildren() {
    for (TreeNode* c : children_) c->haltNode();
  }
  std::vector<TreeNode*> children_;
};

/// A node with exactly one child.
class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  static constexpr NodeKind kKind = NodeKind::Decorator;

  void setChild(TreeNode* child) { child_ = child; }
  TreeNode* child() const { return child_; }
  std::vector<TreeNode*> children() const override { return {child_}; }
  DecoratorNode* asDecorator() final { return this; }

 protected:
  void halt() override { resetChild(); }
  void resetChild() { child_->haltNode(); }
  TreeNode* child_ = nullptr;
};

}  // namespace dronebee::bt
