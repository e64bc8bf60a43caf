#pragma once
// Mocks as data: a JSON file that replaces nodes, chosen by registration ID or by a glob on the
// full path, with scripted behaviour. Used by tests and by `dronebee tree run --mocks`.
//
// {
//   "mocks": [
//     {"id": "TakeOff", "running_ticks": 3, "status": "SUCCESS"},
//     {"path": "Harvest/*/Grasp", "sequence": ["FAILURE", "SUCCESS"]},
//     {"id": "VisualServo", "running_ms": 1500, "status": "SUCCESS",
//      "outputs": {"reached": "true"}, "script": "servo_runs += 1"},
//     {"id": "BatteryAbove", "status": "SUCCESS"}
//   ]
// }
// Fields: "id" or "path" (glob: * any run of characters, ? one character), then
//   "status"        final result (default SUCCESS),
//   "sequence"      statuses returned on successive ticks (the last one repeats),
//   "running_ticks" RUNNING for N ticks of an activation before "status",
//   "running_ms"    RUNNING until T ms of clock have passed since the activation started,
//   "outputs"       output ports to write (as text) when the activation completes,
//   "script"        script to run when the activation completes,
//   "after_ms", "then"  return "status" until T ms of clock after the node's first tick, then
//                   "then" (a kill switch pressed 20 s into the mission, say).
// The first rule that matches a node wins.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bt_core/clock.hpp"
#include "bt_core/status.hpp"

namespace dronebee::bt {

struct MockBehaviour {
  NodeStatus status = NodeStatus::SUCCESS;
  std::vector<NodeStatus> sequence;
  int running_ticks = 0;
  Nanoseconds running_time = 0;
  std::map<std::string, std::string> outputs;
  std::string script;
  Nanoseconds switch_after = -1;  // < 0: never
  NodeStatus then = NodeStatus::FAILURE;
};

struct MockRule {
  std::string id_glob;    // empty: not matched on ID
  std::string path_glob;  // empty: not matched on path
  MockBehaviour behaviour;
  std::string origin;  // "file.json: mocks[2]", for messages
};

class MockSet {
 public:
  /// Throws BuildError (with the file and the rule index) on malformed JSON or fields.
  static MockSet fromFile(const std::string& path);
  static MockSet fromJson(const std::string& text, const std::string& origin = "<mocks>");

  void add(MockRule rule) { rules_.push_back(std::move(rule)); }
  const MockRule* match(const std::string& registration_id, const std::string& path) const;
  const std::vector<MockRule>& rules() const { return rules_; }

 private:
  std::vector<MockRule> rules_;
};

/// Glob match: '*' any run of characters (including '/'), '?' any single character.
bool globMatch(std::string_view pattern, std::string_view text);

}  // namespace dronebee::bt
