#include "bt_core/xml/tree_library.hpp"

#include <filesystem>

#include "bt_core/errors.hpp"

namespace dronebee::bt::xml {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

namespace {
const char* attr(const XMLElement* e, const char* name) {
  return e->Attribute(name);
}

std::string canonical(const std::string& path) {
  std::error_code ec;
  auto p = fs::weakly_canonical(fs::path(path), ec);
  return ec ? path : p.string();
}

[[noreturn]] void throwParseError(const XMLDocument& doc, const std::string& file) {
  throw BuildError(file, doc.ErrorLineNum(),
                   std::string("malformed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : doc.ErrorName()));
}
}  // namespace

const TypeInfo* typeFromName(const std::string& name) {
  if (name == "double") return &typeInfoOf<double>();
  if (name == "float") return &typeInfoOf<float>();
  if (name == "int") return &typeInfoOf<int>();
  if (name == "unsigned int" || name == "unsigned") return &typeInfoOf<unsigned>();
  if (name == "long") return &typeInfoOf<long>();
  if (name == "bool") return &typeInfoOf<bool>();
  if (name == "std::string" || name == "string") return &typeInfoOf<std::string>();
  if (name == "dronebee::bt::NodeStatus" || name == "BT::NodeStatus") return &typeInfoOf<NodeStatus>();
  // our own spelling and BT.CPP's (the models writeTreeNodesModel() and BT.CPP write)
  if (name == "std::vector<double>" || name == "std::vector<double, std::allocator<double> >")
    return &typeInfoOf<std::vector<double>>();
  return nullptr;  // BT::AnyTypeAllowed, BT::Any and types we cannot name: any type
}

void TreeLibrary::clear() {
  documents_.clear();
  loaded_files_.clear();
  trees_.clear();
  declared_.clear();
  subtree_models_.clear();
  main_tree_.clear();
}

void TreeLibrary::loadFile(const std::string& path) {
  const std::string canon = canonical(path);
  if (loaded_files_.count(canon)) return;
  if (!fs::exists(path)) throw BuildError(path, 0, "file not found");
  auto doc = std::make_unique<XMLDocument>();
  if (doc->LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) throwParseError(*doc, path);
  loaded_files_.insert(canon);
  loadDocument(std::move(doc), path, true);
}

void TreeLibrary::loadText(const std::string& xml, const std::string& name) {
  auto doc = std::make_unique<XMLDocument>();
  if (doc->Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) throwParseError(*doc, name);
  loadDocument(std::move(doc), name, true);
}

void TreeLibrary::loadDocument(std::unique_ptr<XMLDocument> doc, const std::string& file, bool top_level) {
  const XMLElement* root = doc->RootElement();
  if (!root || std::string(root->Name()) != "root")
    throw BuildError(file, root ? root->GetLineNum() : 1, "the document element must be <root>");
  if (const char* fmt = attr(root, "BTCPP_format"); fmt && std::string(fmt) != "4")
    throw BuildError(file, root->GetLineNum(), std::string("BTCPP_format=\"") + fmt + "\" is not supported; use \"4\"");
  const std::string dir = fs::path(file).parent_path().string();

  // Models first, so that subtree models are known whichever order the file uses.
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement())
    if (std::string(e->Name()) == "TreeNodesModel") readModels(e, file);

  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "include") {
      const char* p = attr(e, "path");
      if (!p) throw BuildError(file, e->GetLineNum(), "<include> needs a path attribute");
      const fs::path inc = fs::path(p).is_absolute() ? fs::path(p) : fs::path(dir) / p;
      const std::string canon = canonical(inc.string());
      if (loaded_files_.count(canon)) continue;
      if (!fs::exists(inc)) throw BuildError(file, e->GetLineNum(), "included file not found: " + inc.string());
      auto sub = std::make_unique<XMLDocument>();
      if (sub->LoadFile(inc.string().c_str()) != tinyxml2::XML_SUCCESS) throwParseError(*sub, inc.string());
      loaded_files_.insert(canon);
      loadDocument(std::move(sub), inc.string(), false);
    } else if (tag == "BehaviorTree") {
      const char* id = attr(e, "ID");
      if (!id || !*id) throw BuildError(file, e->GetLineNum(), "<BehaviorTree> needs an ID");
      if (trees_.count(id))
        throw BuildError(file, e->GetLineNum(),
                         std::string("BehaviorTree '") + id + "' is defined twice (first in " + trees_.at(id).file +
                             ":" + std::to_string(trees_.at(id).element->GetLineNum()) + ")");
      int children = 0;
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) ++children;
      if (children != 1)
        throw BuildError(
            file, e->GetLineNum(),
            std::string("BehaviorTree '") + id + "' must have exactly one root node, has " + std::to_string(children));
      TreeSource src{id, e, file, std::nullopt};
      trees_.emplace(id, std::move(src));
    } else if (tag != "TreeNodesModel") {
      throw BuildError(file, e->GetLineNum(), "unexpected <" + tag + "> under <root>");
    }
  }
  // Subtree models may be declared in any loaded file, before or after the tree itself.
  for (auto& [id, src] : trees_)
    if (!src.model)
      if (auto m = subtree_models_.find(id); m != subtree_models_.end()) src.model = m->second;

  if (top_level) {
    if (const char* main = attr(root, "main_tree_to_execute")) {
      if (!trees_.count(main))
        throw BuildError(file, root->GetLineNum(),
                         std::string("main_tree_to_execute names '") + main + "', which is not defined");
      main_tree_ = main;
    } else {
      int defined_here = 0;
      std::string only;
      for (const XMLElement* e = root->FirstChildElement("BehaviorTree"); e;
           e = e->NextSiblingElement("BehaviorTree")) {
        ++defined_here;
        only = attr(e, "ID");
      }
      if (defined_here == 1) main_tree_ = only;
    }
  }
  documents_.push_back(std::move(doc));
}

void TreeLibrary::readModels(const XMLElement* models, const std::string& file) {
  for (const XMLElement* e = models->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    NodeManifest m;
    if (tag == "Action")
      m.kind = NodeKind::Action;
    else if (tag == "Condition")
      m.kind = NodeKind::Condition;
    else if (tag == "Control")
      m.kind = NodeKind::Control;
    else if (tag == "Decorator")
      m.kind = NodeKind::Decorator;
    else if (tag == "SubTree")
      m.kind = NodeKind::SubTree;
    else
      throw BuildError(file, e->GetLineNum(), "unknown model element <" + tag + "> in <TreeNodesModel>");
    const char* id = attr(e, "ID");
    if (!id || !*id) throw BuildError(file, e->GetLineNum(), "<" + tag + "> model needs an ID");
    m.id = id;
    m.declared_only = true;
    if (const char* d = attr(e, "description")) m.description = d;
    for (const XMLElement* p = e->FirstChildElement(); p; p = p->NextSiblingElement()) {
      const std::string ptag = p->Name();
      PortInfo port;
      if (ptag == "input_port")
        port.direction = PortDirection::Input;
      else if (ptag == "output_port")
        port.direction = PortDirection::Output;
      else if (ptag == "inout_port")
        port.direction = PortDirection::InOut;
      else if (ptag == "MetadataFields") {
        // BT.CPP's (and writeTreeNodesModel()'s) place for the description
        for (const XMLElement* f = p->FirstChildElement("Metadata"); f; f = f->NextSiblingElement("Metadata"))
          if (const char* d = attr(f, "description")) m.description = d;
        continue;
      } else if (ptag == "description")
        continue;
      else
        throw BuildError(file, p->GetLineNum(), "unknown port element <" + ptag + ">");
      const char* name = attr(p, "name");
      if (!name || !*name) throw BuildError(file, p->GetLineNum(), "<" + ptag + "> needs a name");
      port.name = name;
      if (const char* t = attr(p, "type")) port.type = typeFromName(t);
      if (const char* d = attr(p, "default")) port.default_text = d;
      if (p->GetText()) port.description = p->GetText();
      // A declared input without a default is required, as for registered nodes.
      port.required = port.direction == PortDirection::Input && !port.default_text;
      m.ports.push_back(std::move(port));
    }
    if (m.kind == NodeKind::SubTree)
      subtree_models_[m.id] = std::move(m);
    else
      declared_[m.id] = std::move(m);
  }
}

}  // namespace dronebee::bt::xml
