#pragma once
// Internal: the parsed tree files a factory knows (tinyxml2 stays out of public headers).
#include <tinyxml2.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bt_core/tree_node.hpp"

namespace dronebee::bt::xml {

struct TreeSource {
  std::string id;
  const tinyxml2::XMLElement* element = nullptr;  // the <BehaviorTree>
  std::string file;
  /// Ports declared for this tree as <SubTree ID="..."> in a <TreeNodesModel>.
  std::optional<NodeManifest> model;
};

class TreeLibrary {
 public:
  /// Both throw BuildError with file and line.
  void loadFile(const std::string& path);
  void loadText(const std::string& xml, const std::string& name);
  void clear();

  const std::map<std::string, TreeSource>& trees() const { return trees_; }
  const std::map<std::string, NodeManifest>& declaredModels() const { return declared_; }
  const std::string& mainTree() const { return main_tree_; }
  /// Calls visit(element, file) for every element under every <BehaviorTree>, depth first with a
  /// stack of its own (the nesting of a file is not the depth of this call).
  template <class F>
  void forEachElement(F&& visit) const {
    std::vector<std::pair<const tinyxml2::XMLElement*, const std::string*>> stack;
    for (const auto& [id, src] : trees_) {
      for (const tinyxml2::XMLElement* c = src.element->FirstChildElement(); c; c = c->NextSiblingElement())
        stack.emplace_back(c, &src.file);
      while (!stack.empty()) {
        const auto [e, file] = stack.back();
        stack.pop_back();
        visit(*e, *file);
        for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
          stack.emplace_back(c, file);
      }
    }
  }

 private:
  void loadDocument(std::unique_ptr<tinyxml2::XMLDocument> doc, const std::string& file, bool top_level);
  void readModels(const tinyxml2::XMLElement* models, const std::string& file);

  std::vector<std::unique_ptr<tinyxml2::XMLDocument>> documents_;
  std::set<std::string> loaded_files_;  // canonical paths, so an include cycle loads once
  std::map<std::string, TreeSource> trees_;
  std::map<std::string, NodeManifest> declared_;
  std::map<std::string, NodeManifest> subtree_models_;
  std::string main_tree_;
};

/// Port type names written in <TreeNodesModel> ("double", "int", "std::string", ...), mapped
/// to the engine's types; unknown names become "any".
const TypeInfo* typeFromName(const std::string& name);

}  // namespace dronebee::bt::xml
