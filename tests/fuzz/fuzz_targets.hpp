#pragma once
// The two fuzzed entry points. Both must return normally on any input: user mistakes come out as
// BuildError / ScriptSyntaxError / RuntimeError and are swallowed here; anything else (a crash, a
// sanitizer report, an unexpected exception type, a hang) is a bug.
#include <cstddef>
#include <cstdint>

namespace dronebee::fuzz {

/// Loads the bytes as a tree document and builds every <BehaviorTree> in it (with mocks, probe
/// leaves and declared-only nodes allowed), without ticking.
void fuzzTreeXml(const std::uint8_t* data, std::size_t size);
/// Parses the bytes as a script, and evaluates it against a small blackboard.
void fuzzScript(const std::uint8_t* data, std::size_t size);
/// Evaluation: parses the bytes as a script bound to typed entries (int, unsigned, int64, float,
/// double, bool, string, NodeStatus, untyped), evaluates it eight times over (so "x += x" grows
/// toward the limits), and reads every entry back as a port would.
void fuzzScriptEvaluation(const std::uint8_t* data, std::size_t size);

}  // namespace dronebee::fuzz
