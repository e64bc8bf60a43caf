#include "bt_core/model_export.hpp"

#include <tinyxml2.h>

#include <algorithm>

namespace dronebee::bt {

std::string writeTreeNodesModel(const BehaviorTreeFactory& factory, bool include_builtin) {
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
    if (!m.description.empty()) e->SetAttribute("description", m.description.c_str());
    for (const auto& p : m.ports) {
      const std::string tag = std::string(toString(p.direction)) + "_port";
      auto* pe = doc.NewElement(tag.c_str());
      pe->SetAttribute("name", p.name.c_str());
      pe->SetAttribute("type", p.typeName().c_str());
      if (p.default_text) pe->SetAttribute("default", p.default_text->c_str());
      if (!p.description.empty()) pe->SetText(p.description.c_str());
      e->InsertEndChild(pe);
    }
    models->InsertEndChild(e);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace dronebee::bt
