#pragma once
// Internal: turns a <BehaviorTree> into nodes, binding ports and checking the tree as it goes.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bt_core/factory_impl.hpp"

namespace dronebee::bt {

class TreeBuilder {
 public:
  TreeBuilder(const BehaviorTreeFactory::Impl& factory, Tree& tree) : factory_(factory), tree_(tree) {}
  /// Throws BuildError.
  void build(const std::string& tree_id, const Blackboard::Ptr& root_blackboard);
  /// The IDs of the trees the last build instantiated (the tree itself and every SubTree).
  const std::set<std::string>& instantiatedTrees() const { return instantiated_; }

 private:
  struct Location {
    const std::string& file;  // outlives the build
    int line = 0;
  };
  /// `depth`: nodes above this one in the built tree (checked against limits::kMaxTreeDepth).
  TreeNode* buildElement(const tinyxml2::XMLElement* element, const std::string& parent_path, const Blackboard::Ptr& bb,
                         const std::string& file, int depth);
  TreeNode* buildSubTree(const tinyxml2::XMLElement* element, const std::string& parent_path, const Blackboard::Ptr& bb,
                         const std::string& file, int depth);
  std::string nodePath(const std::string& parent_path, const std::string& name, const Location& where);
  /// Registered manifest + builder for an ID, or a mock/placeholder; throws for unknown IDs.
  std::vector<PortBinding> bindPorts(const tinyxml2::XMLElement* element, const NodeManifest& manifest,
                                     const std::string& path, const Blackboard::Ptr& bb, const Location& where);
  void compileConditions(const tinyxml2::XMLElement* element, NodeConfig& config, const Location& where);
  void checkChildren(const tinyxml2::XMLElement* element, const NodeManifest& manifest, const Location& where);
  Entry& declareKey(const Blackboard::Ptr& bb, const std::string& key, const TypeInfo* type, const std::string& user,
                    const Location& where);
  TreeNode* adopt(std::unique_ptr<TreeNode> node);
  std::uint16_t nextUid(const Location& where);
  void collectWarnings();
  /// Every mock rule by "id" must name a node the build can meet (throws BuildError naming the
  /// mock file, the id and the nearest valid ids).
  void checkMockIds() const;
  /// Keys that some node of any loaded tree writes by name: an output port's key, or a key a
  /// SubTree instance remaps (for the inputs of a tree built on its own that is also a subtree).
  /// `used_as_subtree` gets the IDs that some <SubTree> instantiates.
  std::set<std::string> keysWrittenAnywhere(std::set<std::string>& used_as_subtree) const;

  const BehaviorTreeFactory::Impl& factory_;
  Tree& tree_;
  std::vector<std::string> subtree_stack_;
  std::set<std::string> open_subtrees_;  // subtree_stack_ as a set, for the recursion check
  std::set<std::string> instantiated_;
  std::size_t path_bytes_ = 0;
  std::string root_file_;
  std::map<const Entry*, std::string> typed_by_;  // who gave an entry its type, for messages
  struct KeyUse {
    bool written = false;
    std::string first_reader;
  };
  std::map<const Entry*, KeyUse> key_uses_;
  std::map<std::string, std::shared_ptr<const NodeManifest>> subtree_manifests_;
  std::set<std::string> tree_inputs_;  // ports of the tree being built, when it is a subtree model
};

}  // namespace dronebee::bt
