#include "bt_core/tree_builder.hpp"

#include <optional>
#include <set>

#include "bt_core/decorators/subtree_node.hpp"
#include "bt_core/limits.hpp"
#include "bt_core/mock_node.hpp"
#include "bt_core/script/script.hpp"
#include "bt_core/script/syntax_error.hpp"

namespace dronebee::bt {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

namespace {

constexpr const char* kPreAttributes[] = {"_failureIf", "_successIf", "_skipIf", "_while"};
constexpr const char* kPostAttributes[] = {"_onHalted", "_onFailure", "_onSuccess", "_post"};

bool isExplicitTag(std::string_view tag) {
  return tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator";
}

bool isConditionAttribute(const std::string& name) {
  for (const char* a : kPreAttributes)
    if (name == a) return true;
  for (const char* a : kPostAttributes)
    if (name == a) return true;
  return false;
}

std::string joinNames(const PortsList& ports) {
  std::string out;
  for (const auto& p : ports) out += (out.empty() ? "" : ", ") + p.name;
  return out.empty() ? "none" : out;
}

std::string suggestion(const std::vector<std::string>& names) {
  if (names.empty()) return "";
  std::string out = " (did you mean ";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", '" : "'") + names[i] + "'";
  return out + "?)";
}

// "A -> B -> C", the middle left out when long (a chain of thousands of subtrees stays readable).
std::string chainText(const std::vector<std::string>& ids, const std::string& last) {
  std::string out;
  const std::size_t n = ids.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (n > 8 && i == 3) {
      out += "... (" + std::to_string(n - 6) + " more) -> ";
      i = n - 3;
    }
    out += ids[i] + " -> ";
  }
  return out + last;
}

// A literal against its port's PortLimits (NaN is refused by every floating-point port).
bool literalAccepted(const PortInfo& p, const ValueHolder& value) {
  if (p.type == &typeInfoOf<std::vector<double>>()) {
    for (double x : static_cast<const TypedHolder<std::vector<double>>&>(value).value)
      if (!p.limits.accepts(x)) return false;
    return true;
  }
  ScriptValue number;
  if (!p.type->toScript(value, number) || !number.isNumber()) return true;
  if (!number.isReal() && !p.limits.declared()) return true;
  return p.limits.accepts(number.toDouble());
}

int childCount(const XMLElement* e) {
  int n = 0;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) ++n;
  return n;
}

}  // namespace

std::uint16_t TreeBuilder::nextUid(const Location& where) {
  if (tree_.nodes_.size() >= limits::kMaxTreeNodes)
    throw BuildError(where.file, where.line,
                     "tree '" + tree_.main_tree_id_ + "' has more than " + std::to_string(limits::kMaxTreeNodes) +
                         " nodes as instantiated (each SubTree instance is a copy of its tree); split the mission");
  return static_cast<std::uint16_t>(tree_.nodes_.size() + 1);
}

std::string TreeBuilder::nodePath(const std::string& parent_path, const std::string& name, const Location& where) {
  std::string path = parent_path + "/" + name;
  path_bytes_ += path.size();
  if (path_bytes_ > limits::kMaxPathBytes)
    throw BuildError(where.file, where.line,
                     "tree '" + tree_.main_tree_id_ + "': the node paths take more than " +
                         std::to_string(limits::kMaxPathBytes >> 20) + " MiB (names too long or nested too deep)");
  return path;
}

TreeNode* TreeBuilder::adopt(std::unique_ptr<TreeNode> node) {
  tree_.nodes_.push_back(std::move(node));
  return tree_.nodes_.back().get();
}

void TreeBuilder::build(const std::string& tree_id, const Blackboard::Ptr& root_blackboard) {
  const auto& trees = factory_.library.trees();
  auto it = trees.find(tree_id);
  if (it == trees.end()) {
    std::vector<std::string> ids;
    ids.reserve(trees.size());
    for (const auto& [id, src] : trees) ids.push_back(id);
    throw BuildError("", 0, "no BehaviorTree with ID '" + tree_id + "'" + suggestion(closestNames(tree_id, ids)));
  }
  tree_.clock_ = factory_.clock;
  tree_.main_tree_id_ = tree_id;
  tree_.blackboard_ = root_blackboard;
  TreeContext& ctx = *tree_.context_;
  ctx.enums = factory_.enums;
  if (!root_blackboard->context()) root_blackboard->setContext(std::make_shared<BlackboardContext>());
  ctx.blackboard_context = root_blackboard->context();
  ctx.blackboard_context->enums = &ctx.enums;

  if (const auto& model = it->second.model)
    for (const auto& p : model->ports) tree_inputs_.insert(p.name);  // provided by the instance
  if (factory_.mocks) checkMockIds();
  root_file_ = it->second.file;
  instantiated_.insert(tree_id);
  subtree_stack_.push_back(tree_id);
  open_subtrees_.insert(tree_id);
  tree_.root_ = buildElement(it->second.element->FirstChildElement(), tree_id, root_blackboard, it->second.file, 0);
  open_subtrees_.erase(tree_id);
  subtree_stack_.pop_back();
  collectWarnings();
}

Entry& TreeBuilder::declareKey(const Blackboard::Ptr& bb, const std::string& key, const TypeInfo* type,
                               const std::string& user, const Location& where) {
  try {
    Entry& e = bb->declare(key, type ? *type : anyTypeInfo());
    if (type && !typed_by_.count(&e)) typed_by_[&e] = user + " at " + where.file + ":" + std::to_string(where.line);
    return e;
  } catch (const RuntimeError&) {
    const Entry* existing = bb->getEntry(key);
    const std::string first = existing && typed_by_.count(existing) ? typed_by_.at(existing) : "another port";
    throw BuildError(where.file, where.line,
                     user + " uses {" + key + "} as " + (type ? type->name : "any") + ", but " + first +
                         " uses it as " + (existing ? existing->type().name : "another type"));
  }
}

void TreeBuilder::compileConditions(const XMLElement* element, NodeConfig& config, const Location& where) {
  bool any = false;
  for (const XMLAttribute* a = element->FirstAttribute(); a && !any; a = a->Next()) any = a->Name()[0] == '_';
  if (!any) return;
  auto compile = [&](const char* attr) -> std::shared_ptr<const Script> {
    const char* code = element->Attribute(attr);
    if (!code) return nullptr;
    try {
      auto s = Script::compile(code, *config.blackboard, &tree_.context_->enums);
      for (const auto& v : s->variables()) {
        const Entry* e = config.blackboard->getEntry(v);
        if (e) key_uses_[e].written = true;  // scripts may write any variable they name
      }
      return s;
    } catch (const script::ScriptSyntaxError& e) {
      throw BuildError(where.file, where.line, std::string(attr) + ": " + e.what());
    }
  };
  auto conditions = std::make_shared<NodeConditions>();
  for (std::size_t i = 0; i < conditions->pre.size(); ++i) conditions->pre[i] = compile(kPreAttributes[i]);
  for (std::size_t i = 0; i < conditions->post.size(); ++i) conditions->post[i] = compile(kPostAttributes[i]);
  config.conditions = std::move(conditions);
}

void TreeBuilder::checkChildren(const XMLElement* element, const NodeManifest& m, const Location& where) {
  int lo = m.min_children, hi = m.max_children;
  if (lo < 0) lo = (m.kind == NodeKind::Control || m.kind == NodeKind::Decorator) ? 1 : 0;
  if (hi < 0) hi = m.kind == NodeKind::Control ? 1 << 30 : (m.kind == NodeKind::Decorator ? 1 : 0);
  const int n = childCount(element);
  if (n < lo || n > hi) {
    std::string expect = lo == hi          ? std::to_string(lo)
                         : hi >= (1 << 30) ? "at least " + std::to_string(lo)
                                           : std::to_string(lo) + " to " + std::to_string(hi);
    throw BuildError(where.file, where.line,
                     std::string(toString(m.kind)) + " '" + m.id + "' must have " + expect + " child" +
                         (expect == "1" ? "" : "ren") + ", has " + std::to_string(n));
  }
}

std::vector<PortBinding> TreeBuilder::bindPorts(const XMLElement* element, const NodeManifest& m,
                                                const std::string& path, const Blackboard::Ptr& bb,
                                                const Location& where) {
  // Every attribute must be a port (or one of the special attributes).
  for (const XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    if (name == "name" || name == "ID" || name == "_description" || isConditionAttribute(name)) continue;
    if (name.rfind('_', 0) == 0)
      throw BuildError(where.file, where.line, "unknown attribute '" + name + "' on " + m.id);
    if (!m.findPort(name)) {
      std::vector<std::string> names;
      for (const auto& p : m.ports) names.push_back(p.name);
      throw BuildError(where.file, where.line,
                       m.id + " has no port '" + name + "'" + suggestion(closestNames(name, names)) +
                           "; its ports: " + joinNames(m.ports));
    }
  }
  std::vector<PortBinding> bindings;
  bindings.reserve(m.ports.size());
  for (const PortInfo& p : m.ports) {
    PortBinding b;
    b.name = p.name;
    b.info = &p;
    const char* given = element->Attribute(p.name.c_str());
    if (!given && !p.default_text) {
      if (p.required)
        throw BuildError(where.file, where.line,
                         m.id + " '" + path + "': missing required input port '" + p.name + "'" +
                             (p.description.empty() ? "" : " (" + p.description + ")"));
      bindings.push_back(std::move(b));
      continue;
    }
    b.text = given ? given : *p.default_text;
    const std::string user = m.id + " port '" + p.name + "'";
    if (auto key = keyReference(b.text)) {
      const std::string k = *key == "=" ? p.name : *key;
      b.entry = &declareKey(bb, k, p.type, user, where);
      if (p.direction == PortDirection::Input) {
        auto& use = key_uses_[b.entry];
        if (use.first_reader.empty())
          use.first_reader = user + " of '" + path + "' (" + where.file + ":" + std::to_string(where.line) + ")";
      } else {
        key_uses_[b.entry].written = true;
      }
    } else if (p.direction == PortDirection::Output) {
      throw BuildError(
          where.file, where.line,
          user + " is an output: give it a blackboard key such as {" + p.name + "}, not the literal '" + b.text + "'");
    } else if (p.type) {
      // Parse literals now: a typo like altitude="1.o" fails before take-off, not in flight.
      try {
        auto holder = p.type->make();
        p.type->parse(b.text, *holder, &tree_.context_->enums);
        if (!literalAccepted(p, *holder))
          throw BuildError(where.file, where.line,
                           m.id + " '" + path + "': port '" + p.name + "' = '" + b.text + "' is not valid: it takes " +
                               p.limits.describe());
        b.literal = std::shared_ptr<const ValueHolder>(std::move(holder));
        b.literal_type = p.type;
      } catch (const RuntimeError& e) {
        // A user type without convertFromString can still be fed from the blackboard.
        throw BuildError(where.file, where.line, user + ": " + e.what());
      }
    }
    bindings.push_back(std::move(b));
  }
  return bindings;
}

TreeNode* TreeBuilder::buildElement(const XMLElement* element, const std::string& parent_path,
                                    const Blackboard::Ptr& bb, const std::string& file, int depth) {
  const Location where{file, element->GetLineNum()};
  if (depth >= limits::kMaxTreeDepth)
    throw BuildError(file, where.line,
                     "tree '" + tree_.main_tree_id_ + "' is deeper than " + std::to_string(limits::kMaxTreeDepth) +
                         " nodes (SubTree levels included) here, in " + chainText(subtree_stack_, "..."));
  const std::string_view tag = element->Name();
  if (tag == "SubTree") return buildSubTree(element, parent_path, bb, file, depth);
  std::string id(tag);
  if (isExplicitTag(tag)) {
    const char* explicit_id = element->Attribute("ID");
    if (!explicit_id || !*explicit_id)
      throw BuildError(file, where.line, "<" + std::string(tag) + "> needs an ID attribute");
    id = explicit_id;
  }
  const char* name_attr = element->Attribute("name");
  const std::string name = name_attr && *name_attr ? name_attr : id;
  const std::string path = nodePath(parent_path, name, where);

  // Which implementation: a mock, the registered node, or a placeholder for validation.
  std::shared_ptr<const NodeManifest> manifest;
  const NodeBuilder* builder = nullptr;
  if (auto it = factory_.registered.find(id); it != factory_.registered.end()) {
    manifest = it->second.manifest;
    builder = &it->second.builder;
  } else if (auto d = factory_.library.declaredModels().find(id); d != factory_.library.declaredModels().end()) {
    manifest = std::make_shared<const NodeManifest>(d->second);
  } else {
    std::vector<std::string> names;
    for (const auto& [k, r] : factory_.registered) names.push_back(k);
    for (const auto& [k, mm] : factory_.library.declaredModels()) names.push_back(k);
    for (const auto& [k, src] : factory_.library.trees()) names.push_back(k);
    throw BuildError(file, where.line, "unknown node '" + id + "'" + suggestion(closestNames(id, names)));
  }
  if (isExplicitTag(tag) && tag != toString(manifest->kind))
    throw BuildError(file, where.line,
                     "'" + id + "' is a " + std::string(toString(manifest->kind)) + ", not a " + std::string(tag));
  const MockRule* mock = factory_.mocks ? factory_.mocks->match(id, path) : nullptr;
  if (!mock && !builder && !factory_.allow_unimplemented)
    throw BuildError(file, where.line,
                     "node '" + id +
                         "' is declared in <TreeNodesModel> but has no implementation: "
                         "register it, or substitute it with a mock");
  if (!mock) checkChildren(element, *manifest, where);

  NodeConfig config;
  config.blackboard = bb;
  config.context = tree_.context_.get();
  config.manifest = manifest;
  config.path = path;
  config.uid = nextUid(where);
  config.file = file;
  config.line = where.line;
  if (const char* d = element->Attribute("_description")) config.description = d;
  config.ports = bindPorts(element, *manifest, path, bb, where);
  if (!mock && manifest->check) {
    const std::string why = manifest->check(config.ports, childCount(element));
    if (!why.empty()) throw BuildError(file, where.line, id + " '" + path + "': " + why);
  }
  compileConditions(element, config, where);

  TreeNode* node = nullptr;
  try {
    if (mock)
      node = adopt(std::make_unique<MockNode>(name, std::move(config), mock->behaviour));
    else if (builder)
      node = adopt((*builder)(name, std::move(config)));
    else
      node = adopt(std::make_unique<UnimplementedNode>(name, std::move(config)));
  } catch (const BuildError&) {
    throw;
  } catch (const std::exception& e) {
    throw BuildError(file, where.line, id + " '" + path + "': " + e.what());
  }
  if (id == "Script") {
    // a Script writes the variables it names (as the _post scripts, see compileConditions)
    if (const PortBinding* code = node->binding("code"); code && !code->entry) {
      auto scratch = Blackboard::create();
      try {
        const auto script = Script::compile(code->text, *scratch, nullptr);
        for (const auto& v : script->variables())
          if (const Entry* e = bb->getEntry(v)) key_uses_[e].written = true;
      } catch (const std::exception&) {
        // the node compiled it on its own blackboard; nothing more to learn here
      }
    }
  }
  if (mock) return node;  // a mock replaces the whole subtree below it

  if (auto* control = node->asControl()) {
    for (const XMLElement* c = element->FirstChildElement(); c; c = c->NextSiblingElement())
      control->addChild(buildElement(c, path, bb, file, depth + 1));
  } else if (auto* decorator = node->asDecorator()) {
    decorator->setChild(buildElement(element->FirstChildElement(), path, bb, file, depth + 1));
  } else if (childCount(element) > 0) {
    throw BuildError(file, where.line, id + " is a leaf and cannot have children");
  }
  return node;
}

TreeNode* TreeBuilder::buildSubTree(const XMLElement* element, const std::string& parent_path,
                                    const Blackboard::Ptr& bb, const std::string& file, int depth) {
  const Location where{file, element->GetLineNum()};
  const char* id_attr = element->Attribute("ID");
  if (!id_attr || !*id_attr) throw BuildError(file, where.line, "<SubTree> needs an ID attribute");
  const std::string id = id_attr;
  const auto& trees = factory_.library.trees();
  auto it = trees.find(id);
  if (it == trees.end()) {
    std::vector<std::string> ids;
    ids.reserve(trees.size());
    for (const auto& [k, src] : trees) ids.push_back(k);
    throw BuildError(file, where.line, "SubTree '" + id + "' is not defined" + suggestion(closestNames(id, ids)));
  }
  if (open_subtrees_.count(id))
    throw BuildError(file, where.line, "recursive subtree: " + chainText(subtree_stack_, id));
  // subtree_stack_ holds the tree being built and the subtrees open around this one
  if (static_cast<int>(subtree_stack_.size()) > limits::kMaxSubTreeDepth)
    throw BuildError(file, where.line,
                     "SubTree nesting deeper than " + std::to_string(limits::kMaxSubTreeDepth) +
                         " levels: " + chainText(subtree_stack_, id));
  if (childCount(element) > 0) throw BuildError(file, where.line, "<SubTree> cannot have children");
  const char* name_attr = element->Attribute("name");
  const std::string name = name_attr && *name_attr ? name_attr : id;
  const std::string path = nodePath(parent_path, name, where);
  const auto& model = it->second.model;

  auto child_bb = Blackboard::create(bb);
  const char* autoremap = element->Attribute("_autoremap");
  if (autoremap && std::string(autoremap) == "true") child_bb->enableAutoRemap(true);

  // Remaps and literals from the instance's attributes (plus the model's defaults).
  std::map<std::string, std::string> values;
  for (const XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
    const std::string n = a->Name();
    if (n == "ID" || n == "name" || n == "_autoremap" || n == "_description" || isConditionAttribute(n)) continue;
    if (n.rfind('_', 0) == 0) throw BuildError(file, where.line, "unknown attribute '" + n + "' on SubTree");
    if (model && !model->findPort(n) && !child_bb->autoRemap())
      throw BuildError(file, where.line,
                       "SubTree '" + id + "' has no port '" + n + "'; its ports: " + joinNames(model->ports));
    values[n] = a->Value();
  }
  if (model) {
    for (const auto& p : model->ports) {
      if (values.count(p.name)) continue;
      if (p.default_text)
        values[p.name] = *p.default_text;
      else if (p.required && !child_bb->autoRemap())
        throw BuildError(file, where.line,
                         "SubTree '" + id + "' at '" + path + "': required port '" + p.name +
                             "' is not remapped (add " + p.name + "=\"{some_key}\" or _autoremap=\"true\")");
    }
  }
  std::vector<std::pair<Entry*, std::string>> literals;
  for (const auto& [port, text] : values) {
    if (auto key = keyReference(text)) {
      child_bb->addRemap(port, *key == "=" ? port : *key);
    } else {
      // The literal lives in the subtree's own blackboard; typed once the subtree is built.
      literals.emplace_back(&child_bb->declareLocal(port), text);
    }
  }

  NodeConfig config;
  config.blackboard = bb;
  config.context = tree_.context_.get();
  auto& manifest = subtree_manifests_[id];
  if (!manifest) {
    NodeManifest m;
    m.id = id;
    m.kind = NodeKind::SubTree;
    if (model) m.ports = model->ports;
    manifest = std::make_shared<const NodeManifest>(std::move(m));
  }
  config.manifest = manifest;
  config.path = path;
  config.uid = nextUid(where);
  config.file = file;
  config.line = where.line;
  compileConditions(element, config, where);
  auto* node = static_cast<SubTreeNode*>(adopt(std::make_unique<SubTreeNode>(name, std::move(config), id)));
  node->setSubtreeBlackboard(child_bb);

  instantiated_.insert(id);
  subtree_stack_.push_back(id);
  open_subtrees_.insert(id);
  node->setChild(buildElement(it->second.element->FirstChildElement(), path, child_bb, it->second.file, depth + 1));
  open_subtrees_.erase(id);
  subtree_stack_.pop_back();

  for (auto& [entry, text] : literals) {
    try {
      entry->setFromText(text);
      key_uses_[entry].written = true;
    } catch (const RuntimeError& e) {
      throw BuildError(file, where.line, "SubTree '" + id + "' port '" + entry->key() + "': " + e.what());
    }
  }
  return node;
}

void TreeBuilder::checkMockIds() const {
  std::set<std::string> known;
  for (const auto& [id, r] : factory_.registered) known.insert(id);
  for (const auto& [id, m] : factory_.library.declaredModels()) known.insert(id);
  factory_.library.forEachElement([&](const XMLElement& e, const std::string&) {
    const std::string_view tag = e.Name();
    if (tag == "SubTree") return;
    const char* explicit_id = isExplicitTag(tag) ? e.Attribute("ID") : nullptr;
    known.insert(explicit_id ? std::string(explicit_id) : std::string(tag));
  });
  for (const MockRule& rule : factory_.mocks->rules()) {
    if (rule.id_glob.empty()) continue;
    bool matches = false;
    for (const auto& id : known)
      if ((matches = globMatch(rule.id_glob, id))) break;
    if (matches) continue;
    const std::vector<std::string> names(known.begin(), known.end());
    throw BuildError(rule.origin, 0,
                     "mock \"id\": \"" + rule.id_glob +
                         "\" names no node: none is registered, declared or used in the tree under that ID" +
                         suggestion(closestNames(rule.id_glob, names)));
  }
}

std::set<std::string> TreeBuilder::keysWrittenAnywhere(std::set<std::string>& used_as_subtree) const {
  std::set<std::string> keys;
  auto scratch = Blackboard::create();
  auto scriptVariables = [&](const char* code) {
    if (!code) return;
    try {
      const auto script = Script::compile(code, *scratch, nullptr);
      keys.insert(script->variables().begin(), script->variables().end());
    } catch (const std::exception&) {
      // a syntax error is reported where the script is built
    }
  };
  factory_.library.forEachElement([&](const XMLElement& e, const std::string&) {
    const std::string_view tag = e.Name();
    for (const char* a : kPostAttributes) scriptVariables(e.Attribute(a));
    if (tag == "SubTree") {
      if (const char* id = e.Attribute("ID")) used_as_subtree.insert(id);
      // a remapped or literal port is given to the subtree; the parent's key is what it may write
      for (const XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
        const std::string n = a->Name();
        if (n == "ID" || n == "name" || n[0] == '_') continue;
        keys.insert(n);
        if (auto key = keyReference(a->Value())) keys.insert(*key == "=" ? n : *key);
      }
      return;
    }
    const char* explicit_id = isExplicitTag(tag) ? e.Attribute("ID") : nullptr;
    const std::string id = explicit_id ? std::string(explicit_id) : std::string(tag);
    if (id == "Script") scriptVariables(e.Attribute("code"));
    const NodeManifest* m = nullptr;
    if (auto r = factory_.registered.find(id); r != factory_.registered.end())
      m = r->second.manifest.get();
    else if (auto d = factory_.library.declaredModels().find(id); d != factory_.library.declaredModels().end())
      m = &d->second;
    if (!m) return;
    for (const PortInfo& p : m->ports) {
      if (p.direction == PortDirection::Input) continue;
      const char* given = e.Attribute(p.name.c_str());
      const std::string text = given ? given : p.default_text.value_or("");
      if (auto key = keyReference(text)) keys.insert(*key == "=" ? p.name : *key);
    }
  });
  return keys;
}

void TreeBuilder::collectWarnings() {
  // A tree built on its own that is also some tree's SubTree gets its inputs from the instance:
  // a key of its own blackboard counts as written when any node of the loaded trees writes a key
  // of that name (an output port, its default key included, or a script) or a SubTree instance
  // remaps or sets it.
  std::optional<std::set<std::string>> written_anywhere;
  std::set<std::string> used_as_subtree;
  for (const auto& [entry, use] : key_uses_) {
    if (use.written || use.first_reader.empty() || entry->hasValue()) continue;
    if (&entry->owner() == tree_.blackboard_.get()) {
      if (tree_inputs_.count(entry->key())) continue;
      if (!written_anywhere) written_anywhere = keysWrittenAnywhere(used_as_subtree);
      if (used_as_subtree.count(tree_.main_tree_id_) && written_anywhere->count(entry->key())) continue;
    }
    tree_.warnings_.push_back(use.first_reader + " reads {" + entry->key() +
                              "}, which nothing in the tree writes: set it before ticking");
  }
}

}  // namespace dronebee::bt
