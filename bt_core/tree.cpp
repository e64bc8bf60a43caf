#include "bt_core/tree.hpp"

#include <algorithm>

namespace dronebee::bt {

Tree::Tree() : context_(std::make_unique<TreeContext>()) {}
Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&&) noexcept = default;

Tree::~Tree() {
  // Nodes hold raw pointers to the context; make sure they go first.
  nodes_.clear();
}

NodeStatus Tree::tickOnce() {
  return tick(true);
}

NodeStatus Tree::tickExactlyOnce() {
  return tick(false);
}

NodeStatus Tree::tick(bool follow_wake_ups) {
  if (!root_) throw RuntimeError("Tree::tickOnce: the tree is empty");
  TreeContext& ctx = *context_;
  ctx.tick_time = clock_->now();
  ++ctx.tick_count;
  ctx.blackboard_context->now = ctx.tick_time;
  for (TreeObserver* o : ctx.observers) o->onTickStart(ctx.tick_count, ctx.tick_time);
  ctx.wake_up = false;
  NodeStatus s = root_->executeTick();
  // bounded: one re-tick per node, so a tree that asks on every tick cannot hang the tick
  std::size_t reticks = 0;
  while (follow_wake_ups && ctx.wake_up && s == NodeStatus::RUNNING && reticks++ < nodes_.size()) {
    ctx.wake_up = false;
    s = root_->executeTick();
  }
  ctx.wake_up = false;  // a request left over from tickExactlyOnce() must not carry into the next tick
  for (TreeObserver* o : ctx.observers) o->onTickEnd(ctx.tick_count, ctx.tick_time, s);
  return s;
}

void Tree::haltTree() {
  if (root_) root_->haltNode();
}

TreeNode* Tree::findNode(std::string_view path) const {
  for (const auto& n : nodes_)
    if (n->path() == path) return n.get();
  return nullptr;
}

std::vector<TreeNode*> Tree::findNodesById(std::string_view registration_id) const {
  std::vector<TreeNode*> out;
  for (const auto& n : nodes_)
    if (n->registrationId() == registration_id) out.push_back(n.get());
  return out;
}

void Tree::addObserver(TreeObserver& observer) {
  context_->observers.push_back(&observer);
}

void Tree::removeObserver(TreeObserver& observer) {
  auto& v = context_->observers;
  v.erase(std::remove(v.begin(), v.end(), &observer), v.end());
}

void Tree::addBlackboardWriteCallback(std::function<void(const Entry&)> callback) {
  context_->blackboard_context->on_write.push_back(std::move(callback));
}

}  // namespace dronebee::bt
