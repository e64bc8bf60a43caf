#pragma once
// The sizes the engine accepts. Building, ticking, halting and printing a tree recurse once per
// level of the built tree, and evaluating a script once per level of its expression, so the
// depths are bounded where a file is read or a tree is built: a file past a limit is a BuildError
// (a script's, a ScriptSyntaxError) naming the file and line, never a stack overflow. Real trees
// sit far below these (the harvest mission: 3 SubTree levels, 15 nodes deep).
#include <cstddef>

namespace dronebee::bt::limits {

/// SubTree inside SubTree, counted from the tree being built.
constexpr int kMaxSubTreeDepth = 256;
/// Nodes on one path from the root to a leaf of the built tree, SubTree nodes included.
constexpr int kMaxTreeDepth = 1024;
/// Nodes of one built tree, every SubTree instance counted (uids are 16 bits, as in BT.CPP).
constexpr std::size_t kMaxTreeNodes = 0xFFFF;
/// Bytes of all node paths of one built tree together (a path is every ancestor's name).
constexpr std::size_t kMaxPathBytes = std::size_t{64} << 20;
/// XML element nesting in one file: tinyxml2's own limit (TINYXML2_MAX_ELEMENT_DEPTH, 100 in
/// tinyxml2 9), reported as malformed XML with the line.
/// Nesting of one script expression: operators applied to the result of operators, a flat sum
/// "1+1+...+1" counting one level per '+'.
constexpr int kMaxExpressionDepth = 512;

}  // namespace dronebee::bt::limits
