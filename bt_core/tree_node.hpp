#pragma once
// The base of every node. A node knows its name, full path, uid, registration ID, its port
// bindings (resolved to blackboard entries when the tree was built) and its pre/post-condition
// scripts. executeTick() is the only way in; leaves and controls implement tick() and halt().
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "bt_core/blackboard.hpp"
#include "bt_core/expected.hpp"
#include "bt_core/observer.hpp"
#include "bt_core/ports.hpp"
#include "bt_core/status.hpp"

namespace dronebee::bt {

class Script;  // bt_core/script/script.hpp

/// Per-tree state every node can see: the tick's single clock reading and the observers.
struct TreeContext {
  Nanoseconds tick_time = 0;
  std::uint64_t tick_count = 0;
  std::vector<TreeObserver*> observers;
  std::shared_ptr<BlackboardContext> blackboard_context;
  EnumTable enums;
  /// Set by a node that returns RUNNING only to give the tree a chance to re-check its guards
  /// (AsyncSequence, AsyncFallback; BT.CPP's emitWakeUpSignal()): Tree::tickOnce() then ticks the
  /// root again at once, within the same clock reading.
  bool wake_up = false;
};

/// One port of one node instance, bound when the tree was built.
struct PortBinding {
  std::string name;
  const PortInfo* info = nullptr;
  Entry* entry = nullptr;                      // set when bound to "{key}"
  std::string text;                            // the literal text (or key) as written
  std::shared_ptr<const ValueHolder> literal;  // the literal parsed to the port's type
  const TypeInfo* literal_type = nullptr;
};

/// Description of a registered node type (what Groot2 sees in <TreeNodesModel>).
struct NodeManifest {
  std::string id;
  NodeKind kind = NodeKind::Action;
  PortsList ports;
  std::string description;
  bool builtin = false;
  /// Declared in a tree file's <TreeNodesModel> only: no implementation is registered.
  bool declared_only = false;
  /// Allowed number of children; -1 = the default of the kind (leaves 0, decorators 1,
  /// controls at least 1).
  int min_children = -1;
  int max_children = -1;
  /// What a node checks of its literal ports and its number of children when the tree is built
  /// (Parallel's thresholds, say): the reason the node cannot work, or "" when it can.
  std::string (*check)(const std::vector<PortBinding>& ports, int children) = nullptr;

  const PortInfo* findPort(std::string_view name) const;
};

/// The literal value of a port as parsed when the tree was built, or null (a "{key}", unset, or
/// of another type): for NodeManifest::check.
template <class T>
const T* literalValue(const std::vector<PortBinding>& ports, std::string_view name) {
  for (const auto& b : ports)
    if (b.name == name && b.literal && b.literal_type == &typeInfoOf<T>())
      return &static_cast<const TypedHolder<T>&>(*b.literal).value;
  return nullptr;
}

enum class PreCondition { FailureIf = 0, SuccessIf, SkipIf, While, Count };
enum class PostCondition { OnHalted = 0, OnFailure, OnSuccess, Post, Count };

struct NodeConditions {
  std::array<std::shared_ptr<const Script>, static_cast<std::size_t>(PreCondition::Count)> pre;
  std::array<std::shared_ptr<const Script>, static_cast<std::size_t>(PostCondition::Count)> post;
};

struct NodeConfig {
  Blackboard::Ptr blackboard;
  std::vector<PortBinding> ports;
  TreeContext* context = nullptr;
  std::shared_ptr<const NodeManifest> manifest;
  std::string path;
  std::uint16_t uid = 0;
  std::string file;
  int line = 0;
  std::string description;
  /// The _skipIf ... _post scripts; null when the node has none (most nodes).
  std::shared_ptr<const NodeConditions> conditions;
};

class TreeNode {
 public:
  TreeNode(std::string name, NodeConfig config);
  virtual ~TreeNode();
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  /// Pre-conditions, tick(), post-conditions, status bookkeeping. Exceptions thrown by a leaf come
  /// out as NodeError carrying this node's path.
  NodeStatus executeTick();
  /// Halts the node if it is running (its halt() and _onHalted), leaving it IDLE.
  void haltNode();
  /// Sets the status back to IDLE (after completion), notifying observers.
  void resetStatus() { setStatus(NodeStatus::IDLE); }

  NodeStatus status() const { return status_; }
  const std::string& name() const { return name_; }
  const std::string& path() const { return config_.path; }
  std::uint16_t uid() const { return config_.uid; }
  const std::string& registrationId() const { return config_.manifest->id; }
  NodeKind kind() const { return config_.manifest->kind; }
  const NodeConfig& config() const { return config_; }
  NodeConfig& config() { return config_; }
  const Blackboard::Ptr& blackboard() const { return config_.blackboard; }
  /// The clock reading of the current tick (read once per tick by the tree).
  Nanoseconds now() const { return config_.context->tick_time; }
  std::uint64_t tickCount() const { return config_.context->tick_count; }

  template <class T>
  Expected<T> getInput(std::string_view port) const;
  template <class T>
  Result getInput(std::string_view port, T& destination) const {
    auto v = getInput<T>(port);
    if (!v) return Result::failure(v.error());
    destination = *v;
    return {};
  }
  template <class T>
  Result setOutput(std::string_view port, const T& value);
  /// The binding of a port, or null when the node has no such port.
  const PortBinding* binding(std::string_view port) const;

  /// Children, for visitors (empty for leaves).
  virtual std::vector<TreeNode*> children() const { return {}; }
  /// Cheap downcasts for the builder (dynamic_cast showed up in build-time profiles).
  virtual class ControlNode* asControl() { return nullptr; }
  virtual class DecoratorNode* asDecorator() { return nullptr; }
  /// Why the node's last activation failed, for mission reports and reviews ("" when it did not
  /// fail or gives no reason). Leaves that know more than "FAILURE" override it.
  virtual std::string failureReason() const { return {}; }

 protected:
  virtual NodeStatus tick() = 0;
  /// Stops work in progress. Called only while RUNNING.
  virtual void halt() {}
  /// Asks the tree to tick again at once (see TreeContext::wake_up).
  void emitWakeUpSignal() { config_.context->wake_up = true; }
  void setStatus(NodeStatus s) {
    if (s == status_) return;
    const NodeStatus previous = status_;
    status_ = s;
    if (!config_.context->observers.empty()) notify(previous, s);
  }

 private:
  bool checkPreConditions(NodeStatus& out);
  void runPostConditions(NodeStatus s);
  void runScript(const Script& script);
  void notify(NodeStatus previous, NodeStatus current);
  [[noreturn]] void rethrowWithPath();
  /// A value read from the blackboard (or converted at tick time) against the port's PortLimits:
  /// no allocation unless it is refused.
  template <class T>
  Expected<T> checked(const PortBinding& b, const T& value) const;
  std::string refusal(const PortBinding& b, const std::string& value_text) const;

  std::string name_;
  NodeConfig config_;
  NodeStatus status_ = NodeStatus::IDLE;
  bool has_pre_ = false;
  bool has_post_ = false;
};

// ---- templates ------------------------------------------------------------------------------

template <class T>
Expected<T> TreeNode::getInput(std::string_view port) const {
  const PortBinding* b = binding(port);
  if (!b) return Expected<T>::failure(path() + ": no port named '" + std::string(port) + "'");
  try {
    if (b->entry) {
      if (const T* v = b->entry->exact<T>()) return checked(*b, *v);
      if (!b->entry->hasValue())
        return Expected<T>::failure(path() + ": port '" + b->name + "' reads {" + b->entry->key() +
                                    "}, which has no value yet");
      return checked(*b, b->entry->get<T>());
    }
    // a literal of the port's type was checked when the tree was built
    if (b->literal && b->literal_type == &typeInfoOf<T>()) return static_cast<const TypedHolder<T>&>(*b->literal).value;
    if (!b->literal && b->text.empty() && !b->info->default_text)
      return Expected<T>::failure(path() + ": port '" + b->name + "' is not set");
    return checked(*b, convertFromString<T>(b->text, &config_.context->enums));
  } catch (const std::exception& e) {
    return Expected<T>::failure(path() + ": port '" + b->name + "': " + e.what());
  }
}

template <class T>
Expected<T> TreeNode::checked(const PortBinding& b, const T& value) const {
  if constexpr (std::is_floating_point_v<T> || (std::is_integral_v<T> && !std::is_same_v<T, bool>)) {
    if ((std::is_floating_point_v<T> || b.info->limits.declared()) &&
        !b.info->limits.accepts(static_cast<double>(value)))
      return Expected<T>::failure(refusal(b, valueToText(value)));
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    for (double x : value)
      if (!b.info->limits.accepts(x)) return Expected<T>::failure(refusal(b, valueToText(value)));
  }
  return value;
}

template <class T>
Result TreeNode::setOutput(std::string_view port, const T& value) {
  const PortBinding* b = binding(port);
  if (!b) return Result::failure(path() + ": no port named '" + std::string(port) + "'");
  if (!b->entry) return Result::failure(path() + ": output port '" + b->name + "' is not bound to a key");
  try {
    b->entry->set<T>(value);
  } catch (const std::exception& e) {
    return Result::failure(path() + ": port '" + b->name + "': " + e.what());
  }
  return {};
}

}  // namespace dronebee::bt
