#pragma once
// Keeps every status change in memory: for tests, and for `tree run` summaries.
#include <string>
#include <vector>

#include "bt_core/observer.hpp"
#include "bt_core/tree_node.hpp"

namespace dronebee::bt {

struct RecordedTransition {
  Nanoseconds stamp;
  std::uint64_t tick;
  std::uint16_t uid;
  std::string path;
  std::string registration_id;
  NodeStatus previous;
  NodeStatus current;
};

class TransitionRecorder final : public TreeObserver {
 public:
  void onStatusChange(const StatusChange& c) override {
    transitions_.push_back(
        {c.stamp, c.tick, c.node.uid(), c.node.path(), c.node.registrationId(), c.previous, c.current});
  }
  const std::vector<RecordedTransition>& transitions() const { return transitions_; }
  /// "name:STATUS" for each change of nodes whose name is in `names` (all if empty): compact
  /// sequences for test expectations.
  std::vector<std::string> compact(const std::vector<std::string>& names = {}) const;
  void clear() { transitions_.clear(); }

 private:
  std::vector<RecordedTransition> transitions_;
};

}  // namespace dronebee::bt
