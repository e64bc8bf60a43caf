#include "bt_core/factory.hpp"

#include <algorithm>
#include <set>

#include "bt_core/factory_impl.hpp"
#include "bt_core/tree_builder.hpp"

namespace dronebee::bt {

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::vector<std::string> closestNames(const std::string& name, const std::vector<std::string>& candidates) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(name, c);
    if (d <= std::max<std::size_t>(2, name.size() / 3)) scored.emplace_back(d, c);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && i < 3; ++i) out.push_back(scored[i].second);
  return out;
}

BehaviorTreeFactory::BehaviorTreeFactory() : impl_(std::make_unique<Impl>()) {
  registerBuiltinNodes(*this);
}

BehaviorTreeFactory::~BehaviorTreeFactory() = default;

void BehaviorTreeFactory::registerBuilder(NodeManifest manifest, NodeBuilder builder) {
  if (manifest.id.empty()) throw std::invalid_argument("registerBuilder: empty node ID");
  if (impl_->registered.count(manifest.id))
    throw std::invalid_argument("node ID '" + manifest.id + "' is already registered");
  std::string id = manifest.id;
  impl_->registered.emplace(
      id, RegisteredNode{std::make_shared<const NodeManifest>(std::move(manifest)), std::move(builder)});
}

void BehaviorTreeFactory::registerSimpleAction(const std::string& id, SimpleActionNode::Function fn, PortsList ports) {
  NodeManifest m;
  m.id = id;
  m.kind = NodeKind::Action;
  m.ports = std::move(ports);
  registerBuilder(std::move(m), [fn = std::move(fn)](const std::string& name, NodeConfig config) {
    return std::make_unique<SimpleActionNode>(name, std::move(config), fn);
  });
}

void BehaviorTreeFactory::registerSimpleCondition(const std::string& id, SimpleConditionNode::Function fn,
                                                  PortsList ports) {
  NodeManifest m;
  m.id = id;
  m.kind = NodeKind::Condition;
  m.ports = std::move(ports);
  registerBuilder(std::move(m), [fn = std::move(fn)](const std::string& name, NodeConfig config) {
    return std::make_unique<SimpleConditionNode>(name, std::move(config), fn);
  });
}

void BehaviorTreeFactory::unregisterNode(const std::string& id) {
  impl_->registered.erase(id);
}

void BehaviorTreeFactory::registerScriptingEnum(const std::string& name, std::int64_t value) {
  impl_->enums[name] = value;
}

void BehaviorTreeFactory::registerBehaviorTreeFromFile(const std::string& path) {
  impl_->library.loadFile(path);
}

void BehaviorTreeFactory::registerBehaviorTreeFromText(const std::string& xml, const std::string& name) {
  impl_->library.loadText(xml, name);
}

std::vector<std::string> BehaviorTreeFactory::registeredBehaviorTrees() const {
  std::vector<std::string> out;
  for (const auto& [id, src] : impl_->library.trees()) out.push_back(id);
  return out;
}

std::string BehaviorTreeFactory::mainTreeId() const {
  if (!impl_->library.mainTree().empty()) return impl_->library.mainTree();
  if (impl_->library.trees().size() == 1) return impl_->library.trees().begin()->first;
  throw RuntimeError("no main tree: set main_tree_to_execute or name the tree to create");
}

void BehaviorTreeFactory::clearRegisteredBehaviorTrees() {
  impl_->library.clear();
}

Tree BehaviorTreeFactory::createTree(const std::string& tree_id, Blackboard::Ptr root_blackboard) const {
  Tree tree;
  TreeBuilder(*impl_, tree).build(tree_id, root_blackboard ? std::move(root_blackboard) : Blackboard::create());
  return tree;
}

BehaviorTreeFactory::Validation BehaviorTreeFactory::validateTrees() const {
  std::set<std::string> named_by_subtree;
  impl_->library.forEachElement([&](const tinyxml2::XMLElement& e, const std::string&) {
    if (std::string_view(e.Name()) == "SubTree")
      if (const char* id = e.Attribute("ID")) named_by_subtree.insert(id);
  });
  Validation out;
  std::set<std::string> built;
  auto build = [&](const std::string& id) {
    Tree tree;
    TreeBuilder builder(*impl_, tree);
    builder.build(id, Blackboard::create());
    built.insert(builder.instantiatedTrees().begin(), builder.instantiatedTrees().end());
    out.nodes += tree.nodes().size();
    for (const auto& w : tree.warnings()) out.warnings.push_back(id + ": " + w);
  };
  const auto& trees = impl_->library.trees();
  for (const auto& [id, src] : trees)
    if (!named_by_subtree.count(id)) build(id);
  for (const auto& [id, src] : trees)
    if (!built.count(id)) build(id);
  out.trees = trees.size();
  return out;
}

Tree BehaviorTreeFactory::createTreeFromText(const std::string& xml, Blackboard::Ptr root_blackboard) {
  impl_->library.clear();
  registerBehaviorTreeFromText(xml);
  return createMainTree(std::move(root_blackboard));
}

Tree BehaviorTreeFactory::createTreeFromFile(const std::string& path, Blackboard::Ptr root_blackboard) {
  impl_->library.clear();
  registerBehaviorTreeFromFile(path);
  return createMainTree(std::move(root_blackboard));
}

void BehaviorTreeFactory::setClock(std::shared_ptr<const Clock> clock) {
  if (!clock) throw std::invalid_argument("setClock: null clock");
  impl_->clock = std::move(clock);
}

void BehaviorTreeFactory::setMocks(std::shared_ptr<const MockSet> mocks) {
  impl_->mocks = std::move(mocks);
}

void BehaviorTreeFactory::allowUnimplementedNodes(bool allow) {
  impl_->allow_unimplemented = allow;
}

std::vector<NodeManifest> BehaviorTreeFactory::manifests() const {
  std::vector<NodeManifest> out;
  for (const auto& [id, r] : impl_->registered) out.push_back(*r.manifest);
  for (const auto& [id, m] : impl_->library.declaredModels())
    if (!impl_->registered.count(id)) out.push_back(m);
  return out;
}

const NodeManifest* BehaviorTreeFactory::manifest(const std::string& id) const {
  if (auto it = impl_->registered.find(id); it != impl_->registered.end()) return it->second.manifest.get();
  const auto& declared = impl_->library.declaredModels();
  if (auto it = declared.find(id); it != declared.end()) return &it->second;
  return nullptr;
}

const EnumTable& BehaviorTreeFactory::enums() const {
  return impl_->enums;
}

std::vector<std::string> BehaviorTreeFactory::closestIds(const std::string& id) const {
  std::vector<std::string> names;
  for (const auto& [k, r] : impl_->registered) names.push_back(k);
  for (const auto& [k, m] : impl_->library.declaredModels()) names.push_back(k);
  return closestNames(id, names);
}

}  // namespace dronebee::bt
