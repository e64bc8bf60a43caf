#include "ros/tree_xml.hpp"

#include <tinyxml2.h>

#include <cstdio>
#include <map>
#include <stdexcept>

#include "bt_core/decorators/subtree_node.hpp"

namespace dronebee::ros {
namespace {

void writeNode(const bt::TreeNode& node, tinyxml2::XMLElement* parent, std::map<std::string, bt::NodeKind>& kinds) {
  tinyxml2::XMLElement* e = parent->InsertNewChildElement(node.registrationId().c_str());
  kinds.emplace(node.registrationId(), node.kind());
  if (node.name() != node.registrationId()) e->SetAttribute("name", node.name().c_str());
  if (auto* sub = dynamic_cast<const bt::SubTreeNode*>(&node)) e->SetAttribute("ID", sub->subtreeId().c_str());
  for (const auto& b : node.config().ports)
    if (!b.text.empty()) e->SetAttribute(b.name.c_str(), b.text.c_str());
  e->SetAttribute("_uid", node.uid());
  e->SetAttribute("_fullpath", node.path().c_str());
  for (const bt::TreeNode* c : node.children()) writeNode(*c, e, kinds);
}

void readNode(const tinyxml2::XMLElement* e, int parent, int depth, const std::map<std::string, std::string>& kinds,
              TreeDescription& out) {
  TreeNodeInfo n;
  n.id = e->Name();
  n.name = e->Attribute("name") ? e->Attribute("name") : n.id;
  n.uid = static_cast<std::uint16_t>(e->UnsignedAttribute("_uid"));
  n.path = e->Attribute("_fullpath") ? e->Attribute("_fullpath") : n.name;
  auto k = kinds.find(n.id);
  n.kind = k != kinds.end() ? k->second : "Action";
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    if (name != "name" && name != "_uid" && name != "_fullpath") n.ports.emplace_back(name, a->Value());
  }
  n.parent = parent;
  n.depth = depth;
  const int self = static_cast<int>(out.nodes.size());
  out.nodes.push_back(std::move(n));
  if (parent >= 0) out.nodes[static_cast<std::size_t>(parent)].children.push_back(self);
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    readNode(c, self, depth + 1, kinds, out);
}

}  // namespace

std::string instantiatedTreeXml(const bt::Tree& tree) {
  tinyxml2::XMLDocument doc;
  tinyxml2::XMLElement* root = doc.NewElement("root");
  doc.InsertEndChild(root);
  root->SetAttribute("BTCPP_format", "4");
  root->SetAttribute("main_tree_to_execute", tree.mainTreeId().c_str());
  tinyxml2::XMLElement* bt_elem = root->InsertNewChildElement("BehaviorTree");
  bt_elem->SetAttribute("ID", tree.mainTreeId().c_str());
  std::map<std::string, bt::NodeKind> kinds;
  if (tree.rootNode()) writeNode(*tree.rootNode(), bt_elem, kinds);
  tinyxml2::XMLElement* model = root->InsertNewChildElement("TreeNodesModel");
  for (const auto& [id, kind] : kinds)
    model->InsertNewChildElement(std::string(bt::toString(kind)).c_str())->SetAttribute("ID", id.c_str());
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

std::string fnv1aHex(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

int TreeDescription::indexOfUid(std::uint16_t uid) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].uid == uid) return static_cast<int>(i);
  return -1;
}

TreeDescription parseTreeXml(const std::string& xml) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(std::string("tree XML in the bag does not parse: ") + doc.ErrorStr());
  const tinyxml2::XMLElement* root = doc.FirstChildElement("root");
  if (!root) throw std::runtime_error("tree XML in the bag has no <root>");
  TreeDescription out;
  if (const char* m = root->Attribute("main_tree_to_execute")) out.main_tree_id = m;
  std::map<std::string, std::string> kinds;
  if (const tinyxml2::XMLElement* model = root->FirstChildElement("TreeNodesModel"))
    for (const tinyxml2::XMLElement* e = model->FirstChildElement(); e; e = e->NextSiblingElement())
      if (const char* id = e->Attribute("ID")) kinds[id] = e->Name();
  const tinyxml2::XMLElement* bt_elem = root->FirstChildElement("BehaviorTree");
  if (bt_elem && bt_elem->FirstChildElement()) readNode(bt_elem->FirstChildElement(), -1, 0, kinds, out);
  return out;
}

}  // namespace dronebee::ros
