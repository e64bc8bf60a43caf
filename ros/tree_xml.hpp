#pragma once
// The tree as it was instantiated, as text that travels in the bag (dronebee_msgs/BehaviorTree):
// BT.CPP v4 XML with subtrees expanded inline, each node with `_uid` and `_fullpath` (as BT.CPP's
// WriteTreeToXML metadata), its name and ports as bound, and a <TreeNodesModel> with each ID's
// kind. Review reads this back (parseTreeXml), so it never needs the tree files of the mission.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "bt_core/tree.hpp"

namespace dronebee::ros {

std::string instantiatedTreeXml(const bt::Tree& tree);

/// FNV-1a 64-bit, as 16 lowercase hex digits: the tree hash of the BehaviorTree message.
std::string fnv1aHex(std::string_view text);

struct TreeNodeInfo {
  std::uint16_t uid = 0;
  std::string path;
  std::string id;  // registration ID
  std::string name;
  std::string kind;  // Action, Condition, Control, Decorator, SubTree
  std::vector<std::pair<std::string, std::string>> ports;
  int parent = -1;  // index into TreeDescription::nodes
  int depth = 0;
  std::vector<int> children;
};

struct TreeDescription {
  std::string main_tree_id;
  std::vector<TreeNodeInfo> nodes;  // depth first, as in the XML
  /// Index of the node with this uid, or -1.
  int indexOfUid(std::uint16_t uid) const;
};

/// Throws std::runtime_error on malformed XML.
TreeDescription parseTreeXml(const std::string& xml);

}  // namespace dronebee::ros
