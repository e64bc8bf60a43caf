#pragma once
// What `tree run` and `tree record` share: a tree file (with optional mocks) built on a SimClock
// and ticked at a fixed period until it finishes or a tick limit is reached.
#include <memory>

#include "apps/cli_args.hpp"
#include "bt_core/factory.hpp"

namespace dronebee::apps {

struct TreeSession {
  std::shared_ptr<bt::SimClock> clock = std::make_shared<bt::SimClock>();
  bt::BehaviorTreeFactory factory;
  bt::Tree tree;
  double period_ms = 20.0;
  long long max_ticks = 100000;

  /// Reads FILE, --mocks, --tree, --tick-period-ms and --max-ticks (which the caller declared) and
  /// builds the tree. Throws CliError for bad options, bt::BuildError for a bad tree or mock file.
  void load(const CliArgs& args);
  /// Ticks (the first at the clock's start) until the root completes or max_ticks; a NodeError
  /// thrown by a node propagates.
  bt::NodeStatus tickUntilDone();
};

}  // namespace dronebee::apps
