#include "bt_core/model_export.hpp"

#include <tinyxml2.h>

#include <algorithm>

namespace dronebee::bt {

namespace {
// The type attribute as BT.CPP writes it: BT.CPP types untyped ports BT::AnyTypeAllowed, and the
// ports that name an entry (WasEntryUpdated, say) BT::Any.
std::string portTypeAttribute(const PortInfo& p) {
  if (!p.type) return p.any_value ? "BT::Any" : "BT::AnyTypeAllowed";
  return btcppTypeName(p.type->index);
}
}  // namespace

std::string writeTreeNodesModel(const BehaviorTreeFactory& factory, bool include_builtin) {
  // The layout of BT.CPP 4.10's writeTreeNodesModelXML(), so Groot2 reads both alike: models in
  // ID order, a port's description as its text, and the node's description as the metadata
  // <MetadataFields><Metadata description="..."/></MetadataFields> (BT.CPP's manifests carry
  // descriptions only as metadata; Groot2 shows them from there).
  tinyxml2::XMLDocument doc;
  auto* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertEndChild(root);
  auto* models = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(models);
  auto manifests = factory.manifests();
  std::sort(manifests.begin(), manifests.end(),
            [](const NodeManifest& a, const NodeManifest& b) { return a.id < b.id; });
  for (const auto& m : manifests) {
    if (m.builtin && !include_builtin) continue;
    auto* e = doc.NewElement(std::string(toString(m.kind)).c_str());
    e->SetAttribute("ID", m.id.c_str());
    for (const auto& p : m.ports) {
      const std::string tag = std::string(toString(p.direction)) + "_port";
      auto* pe = doc.NewElement(tag.c_str());
      pe->SetAttribute("name", p.name.c_str());
      pe->SetAttribute("type", portTypeAttribute(p).c_str());
      if (p.default_text) pe->SetAttribute("default", p.default_text->c_str());
      if (!p.description.empty()) pe->SetText(p.description.c_str());
      e->InsertEndChild(pe);
    }
    if (!m.description.empty()) {
      auto* fields = doc.NewElement("MetadataFields");
      auto* field = doc.NewElement("Metadata");
      field->SetAttribute("description", m.description.c_str());
      fields->InsertEndChild(field);
      e->InsertEndChild(fields);
    }
    models->InsertEndChild(e);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace dronebee::bt
