#include "apps/tree_session.hpp"

#include <CLI/CLI.hpp>

#include "apps/option_checks.hpp"
#include "runtime/data_files.hpp"

namespace dronebee::apps {

void addTreeSessionOptions(CLI::App& app, TreeSessionOptions& o) {
  app.add_option("FILE", o.file, "the tree XML")->required();
  app.add_option("--mocks", o.mocks, "mock leaves from this JSON (format: bt_core/mocks.hpp)");
  app.add_option("--tick-period-ms", o.period_ms, "simulated milliseconds between ticks")->check(checks::positive());
  app.add_option("--max-ticks", o.max_ticks, "give up (exit 2) after this many ticks")->check(checks::count());
  app.add_option("--tree", o.tree, "the BehaviorTree ID to run (default: the file's main tree)");
}

void TreeSession::load(const TreeSessionOptions& session_options) {
  options = session_options;
  factory.setClock(clock);
  if (!options.mocks.empty())
    factory.setMocks(std::make_shared<bt::MockSet>(bt::MockSet::fromFile(runtime::findDataFile(options.mocks))));
  factory.registerBehaviorTreeFromFile(runtime::findDataFile(options.file));
  tree = factory.createTree(options.tree.empty() ? factory.mainTreeId() : options.tree);
}

bt::NodeStatus TreeSession::tickUntilDone() {
  bt::NodeStatus status = bt::NodeStatus::RUNNING;
  for (long long i = 0; i < options.max_ticks && status == bt::NodeStatus::RUNNING; ++i) {
    if (i > 0) clock->advance(bt::fromMillis(options.period_ms));
    status = tree.tickOnce();
  }
  return status;
}

}  // namespace dronebee::apps
