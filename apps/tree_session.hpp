#pragma once
// What `tree run` and `tree record` share: a tree file (with optional mocks) built on a SimClock
// and ticked at a fixed period until it finishes or a tick limit is reached.
#include <memory>
#include <string>

#include "bt_core/factory.hpp"

namespace CLI {
class App;
}

namespace dronebee::apps {

struct TreeSessionOptions {
  std::string file;   // the tree XML
  std::string mocks;  // a mock JSON, or empty
  std::string tree;   // the BehaviorTree ID to run, or empty: the file's main tree
  double period_ms = 20.0;
  long long max_ticks = 100000;
};

/// Declares FILE, --mocks, --tree, --tick-period-ms and --max-ticks on `app`, bound to `options`.
void addTreeSessionOptions(CLI::App& app, TreeSessionOptions& options);

struct TreeSession {
  std::shared_ptr<bt::SimClock> clock = std::make_shared<bt::SimClock>();
  bt::BehaviorTreeFactory factory;
  bt::Tree tree;
  TreeSessionOptions options;

  /// Finds the files (runtime::findDataFile) and builds the tree. Throws std::runtime_error for
  /// a file found nowhere, bt::BuildError for a bad tree or mock file.
  void load(const TreeSessionOptions& session_options);
  /// Ticks (the first at the clock's start) until the root completes or max_ticks; a NodeError
  /// thrown by a node propagates.
  bt::NodeStatus tickUntilDone();
};

}  // namespace dronebee::apps
