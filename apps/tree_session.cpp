#include "apps/tree_session.hpp"

namespace dronebee::apps {

void TreeSession::load(const CliArgs& args) {
  if (args.positionals().size() != 1) throw CliError("give exactly one tree file");
  period_ms = args.number("tick-period-ms", period_ms);
  max_ticks = args.integer("max-ticks", max_ticks);
  if (period_ms <= 0) throw CliError("--tick-period-ms must be positive");
  if (max_ticks <= 0) throw CliError("--max-ticks must be positive");
  factory.setClock(clock);
  if (auto m = args.value("mocks")) factory.setMocks(std::make_shared<bt::MockSet>(bt::MockSet::fromFile(*m)));
  factory.registerBehaviorTreeFromFile(args.positionals()[0]);
  tree = factory.createTree(args.valueOr("tree", factory.mainTreeId()));
}

bt::NodeStatus TreeSession::tickUntilDone() {
  bt::NodeStatus status = bt::NodeStatus::RUNNING;
  for (long long i = 0; i < max_ticks && status == bt::NodeStatus::RUNNING; ++i) {
    if (i > 0) clock->advance(bt::fromMillis(period_ms));
    status = tree.tickOnce();
  }
  return status;
}

}  // namespace dronebee::apps
