#pragma once
#include <string>

#include "bt_core/factory.hpp"

namespace dronebee::bt {

/// The registered (and declared) node models as a <TreeNodesModel> document Groot2 loads, laid
/// out as BT.CPP 4.10's writeTreeNodesModelXML() writes it (descriptions under <MetadataFields>,
/// BT.CPP's type names). Built-in nodes are left out unless asked for: Groot2 knows them already.
std::string writeTreeNodesModel(const BehaviorTreeFactory& factory, bool include_builtin);

}  // namespace dronebee::bt
