#pragma once
// Registers node types and tree files, and builds trees. Everything a tree can get wrong is
// checked here, when it is built, and reported as a BuildError naming the file and line:
// malformed XML, unknown node IDs (with the nearest names), unknown ports, missing required
// inputs, literals that do not convert or that a port's limits refuse (ports.hpp), thresholds
// that do not fit the children (Parallel), conflicting port types on one key, child counts,
// subtrees missing a required remap, recursive subtrees, script syntax, mock rules naming no
// node, and trees past the engine's sizes (bt_core/limits.hpp: 256 SubTree levels, 1024 nodes
// deep, 65535 nodes, 512 levels of one script expression).
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bt_core/clock.hpp"
#include "bt_core/leaf_nodes.hpp"
#include "bt_core/mocks.hpp"
#include "bt_core/tree.hpp"

namespace dronebee::bt {

using NodeBuilder = std::function<std::unique_ptr<TreeNode>(const std::string& name, NodeConfig config)>;

namespace detail {
template <class T, class = void>
struct HasProvidedPorts : std::false_type {};
template <class T>
struct HasProvidedPorts<T, std::void_t<decltype(T::providedPorts())>> : std::true_type {};
}  // namespace detail

class BehaviorTreeFactory {
 public:
  BehaviorTreeFactory();  // with every built-in node registered
  ~BehaviorTreeFactory();
  BehaviorTreeFactory(const BehaviorTreeFactory&) = delete;
  BehaviorTreeFactory& operator=(const BehaviorTreeFactory&) = delete;

  /// T derives from a leaf, control or decorator base and is constructible from
  /// (const std::string& name, NodeConfig config, extra...). Its static providedPorts(), if any,
  /// declares its ports. `extra` are stored and passed to every instance (services, say).
  template <class T, class... Extra>
  void registerNodeType(const std::string& id, Extra... extra) {
    NodeManifest m;
    m.id = id;
    m.kind = T::kKind;
    if constexpr (detail::HasProvidedPorts<T>::value) m.ports = T::providedPorts();
    registerBuilder(std::move(m), [extra...](const std::string& name, NodeConfig config) {
      return std::make_unique<T>(name, std::move(config), extra...);
    });
  }
  void registerBuilder(NodeManifest manifest, NodeBuilder builder);
  void registerSimpleAction(const std::string& id, SimpleActionNode::Function fn, PortsList ports = {});
  void registerSimpleCondition(const std::string& id, SimpleConditionNode::Function fn, PortsList ports = {});
  void unregisterNode(const std::string& id);

  /// Names usable in scripts and by enum-typed ports, e.g. registerScriptingEnum("RED", 0).
  void registerScriptingEnum(const std::string& name, std::int64_t value);
  template <class E>
  void registerScriptingEnums(std::initializer_list<std::pair<const char*, E>> values) {
    for (const auto& [name, v] : values) registerScriptingEnum(name, static_cast<std::int64_t>(v));
  }

  /// Loads <BehaviorTree>s, <include>s and <TreeNodesModel> from a file or a string.
  void registerBehaviorTreeFromFile(const std::string& path);
  void registerBehaviorTreeFromText(const std::string& xml, const std::string& name = "<text>");
  std::vector<std::string> registeredBehaviorTrees() const;
  /// main_tree_to_execute of the most recently loaded file, or its only tree.
  std::string mainTreeId() const;
  void clearRegisteredBehaviorTrees();

  Tree createTree(const std::string& tree_id, Blackboard::Ptr root_blackboard = nullptr) const;

  /// What validateTrees() found.
  struct Validation {
    std::size_t trees = 0;              // loaded trees, each built at least once
    std::size_t nodes = 0;              // nodes of the trees built, as instantiated
    std::vector<std::string> warnings;  // "TreeID: warning text"
  };
  /// Builds every loaded tree, each as few times as it can: every tree no <SubTree> names (with
  /// its subtrees, so their inputs are checked where they are remapped), then every tree not
  /// reached that way (one only reached through a cycle, say). Not once per reference: a chain
  /// T0 -> T1 -> ... -> Tn is built once, not n times. Throws BuildError at the first error.
  Validation validateTrees() const;
  Tree createMainTree(Blackboard::Ptr root_blackboard = nullptr) const {
    return createTree(mainTreeId(), std::move(root_blackboard));
  }
  Tree createTreeFromText(const std::string& xml, Blackboard::Ptr root_blackboard = nullptr);
  Tree createTreeFromFile(const std::string& path, Blackboard::Ptr root_blackboard = nullptr);

  /// The clock trees read once per tick. Default: a SimClock frozen at 0.
  void setClock(std::shared_ptr<const Clock> clock);
  /// Replace matching nodes with scripted mocks in every tree built from now on.
  void setMocks(std::shared_ptr<const MockSet> mocks);
  /// For validation tools: nodes known only from a file's <TreeNodesModel> build as placeholders
  /// that refuse to tick, instead of failing the build.
  void allowUnimplementedNodes(bool allow);

  /// Registered node types plus the nodes declared in loaded files' <TreeNodesModel>.
  std::vector<NodeManifest> manifests() const;
  const NodeManifest* manifest(const std::string& id) const;
  const EnumTable& enums() const;
  /// Up to three registered IDs closest to `id` (edit distance), for "did you mean" messages.
  std::vector<std::string> closestIds(const std::string& id) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Registers the built-in control, decorator and action nodes of BT.CPP v4.
void registerBuiltinNodes(BehaviorTreeFactory& factory);

}  // namespace dronebee::bt
