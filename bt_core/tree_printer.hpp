#pragma once
#include <ostream>

#include "bt_core/tree.hpp"

namespace dronebee::bt {

/// Indented outline of a built tree: kind, ID, name, ports as bound, current status.
void printTree(const Tree& tree, std::ostream& out, bool with_status = false);

}  // namespace dronebee::bt
