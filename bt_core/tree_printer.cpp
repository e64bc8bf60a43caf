#include "bt_core/tree_printer.hpp"

#include <utility>
#include <vector>

#include "bt_core/decorators/subtree_node.hpp"

namespace dronebee::bt {

namespace {
void printNode(const TreeNode& node, int depth, std::ostream& out, bool with_status) {
  out << std::string(static_cast<std::size_t>(depth) * 2, ' ') << node.registrationId();
  if (node.name() != node.registrationId()) out << " \"" << node.name() << "\"";
  for (const auto& b : node.config().ports) {
    if (b.text.empty() && !b.entry) continue;
    out << " " << b.name << "=" << b.text;
  }
  if (auto* sub = dynamic_cast<const SubTreeNode*>(&node)) {
    for (const auto& [child, parent] : sub->subtreeBlackboard()->remaps()) out << " " << child << "={" << parent << "}";
    if (sub->subtreeBlackboard()->autoRemap()) out << " _autoremap=true";
  }
  out << "  (" << toString(node.kind()) << ", uid " << node.uid() << ")";
  if (with_status) out << " [" << toString(node.status()) << "]";
  out << "\n";
}
}  // namespace

void printTree(const Tree& tree, std::ostream& out, bool with_status) {
  out << "BehaviorTree " << tree.mainTreeId() << "\n";
  if (!tree.rootNode()) return;
  // depth first with a stack of our own: the depth of the tree is not the depth of this call
  std::vector<std::pair<const TreeNode*, int>> stack{{tree.rootNode(), 1}};
  while (!stack.empty()) {
    const auto [node, depth] = stack.back();
    stack.pop_back();
    printNode(*node, depth, out, with_status);
    const auto children = node->children();
    for (auto c = children.rbegin(); c != children.rend(); ++c) stack.emplace_back(*c, depth + 1);
  }
}

}  // namespace dronebee::bt
