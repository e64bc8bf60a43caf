#pragma once
// A built tree: owns its nodes, its blackboards and its context. tickOnce() reads the clock
// exactly once and stamps everything that happens during the tick with that reading.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "bt_core/clock.hpp"
#include "bt_core/tree_node.hpp"

namespace dronebee::bt {

class Tree {
 public:
  Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  ~Tree();

  /// One tick of the tree. Throws NodeError (with the failing node's path) if a node throws.
  /// As BT.CPP's tickOnce(), the root is ticked again at once while a node asked for it
  /// (AsyncSequence, AsyncFallback), within the same clock reading and tick count; at most once
  /// more per node of the tree, so a tree that asks every time cannot hang the tick.
  NodeStatus tickOnce();
  /// Exactly one tick of the root, ignoring such requests (BT.CPP's tickExactlyOnce()).
  NodeStatus tickExactlyOnce();
  /// Halts every running node (each leaves the vehicle safe in its onHalted) and resets the tree.
  void haltTree();

  TreeNode* rootNode() const { return root_; }
  const Blackboard::Ptr& rootBlackboard() const { return blackboard_; }
  /// Every node, depth first (uid order).
  const std::vector<std::unique_ptr<TreeNode>>& nodes() const { return nodes_; }
  TreeNode* findNode(std::string_view path) const;
  std::vector<TreeNode*> findNodesById(std::string_view registration_id) const;

  void addObserver(TreeObserver& observer);
  void removeObserver(TreeObserver& observer);
  /// Called with every blackboard write (key, type, value as text available on the Entry).
  void addBlackboardWriteCallback(std::function<void(const Entry&)> callback);

  std::uint64_t tickCount() const { return context_->tick_count; }
  Nanoseconds lastTickTime() const { return context_->tick_time; }
  const Clock& clock() const { return *clock_; }
  const std::string& mainTreeId() const { return main_tree_id_; }
  /// Non-fatal findings of the build-time checks (e.g. an input key nothing writes).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  friend class TreeBuilder;
  NodeStatus tick(bool follow_wake_ups);
  std::unique_ptr<TreeContext> context_;
  std::vector<std::unique_ptr<TreeNode>> nodes_;
  TreeNode* root_ = nullptr;
  Blackboard::Ptr blackboard_;
  std::shared_ptr<const Clock> clock_;
  std::string main_tree_id_;
  std::vector<std::string> warnings_;
};

}  // namespace dronebee::bt
