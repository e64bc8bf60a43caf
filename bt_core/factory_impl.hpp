#pragma once
// Internal state of BehaviorTreeFactory, shared with the TreeBuilder.
#include <map>
#include <memory>
#include <string>

#include "bt_core/factory.hpp"
#include "bt_core/xml/tree_library.hpp"

namespace dronebee::bt {

struct RegisteredNode {
  std::shared_ptr<const NodeManifest> manifest;
  NodeBuilder builder;
};

struct BehaviorTreeFactory::Impl {
  std::map<std::string, RegisteredNode> registered;
  EnumTable enums;
  xml::TreeLibrary library;
  std::shared_ptr<const Clock> clock = std::make_shared<SimClock>();
  std::shared_ptr<const MockSet> mocks;
  bool allow_unimplemented = false;
};

/// Edit distance, for "did you mean".
std::size_t editDistance(std::string_view a, std::string_view b);
std::vector<std::string> closestNames(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace dronebee::bt
