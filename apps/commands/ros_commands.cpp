// `dronebee tree record FILE --bag OUT [--mocks M.json] ...`: `tree run` with the mission recorder
// attached (tree, status changes, ticks, blackboard) writing a rosbag, optionally publishing.
#ifdef DRONEBEE_HAVE_ROS
#include <iostream>

#include "apps/command_registry.hpp"
#include "bt_core/factory.hpp"
#include "ros/mission_recorder.hpp"

namespace dronebee::apps {
namespace {

int record(const CliArgs& args) {
  args.declare({"mocks", "tick-period-ms", "max-ticks", "tree", "bag", "queue"}, {"quiet"});
  if (args.positionals().size() != 1) throw CliError("give exactly one tree file");
  const auto bag = args.value("bag");
  if (!bag) throw CliError("give --bag OUT.bag");
  const double period_ms = args.number("tick-period-ms", 20.0);
  const long long max_ticks = args.integer("max-ticks", 100000);
  if (period_ms <= 0 || max_ticks <= 0) throw CliError("--tick-period-ms and --max-ticks must be positive");

  auto clock = std::make_shared<bt::SimClock>();
  bt::BehaviorTreeFactory factory;
  factory.setClock(clock);
  bt::Tree tree;
  try {
    if (auto m = args.value("mocks")) factory.setMocks(std::make_shared<bt::MockSet>(bt::MockSet::fromFile(*m)));
    factory.registerBehaviorTreeFromFile(args.positionals()[0]);
    tree = factory.createTree(args.valueOr("tree", factory.mainTreeId()));
  } catch (const bt::BuildError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  ros::RecorderOptions options;
  options.queue_capacity = static_cast<std::size_t>(args.integer("queue", 1 << 16));
  auto recorder = ros::makeBagRecorder(tree, *bag, options);
  bt::NodeStatus status = bt::NodeStatus::RUNNING;
  try {
    for (long long i = 0; i < max_ticks && status == bt::NodeStatus::RUNNING; ++i) {
      if (i > 0) clock->advance(bt::fromMillis(period_ms));
      status = tree.tickOnce();
    }
  } catch (const bt::NodeError& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
  if (status == bt::NodeStatus::RUNNING) tree.haltTree();
  recorder->close();
  const ros::RecorderStats s = recorder->stats();
  if (!s.error.empty()) std::cerr << "error: " << s.error << "\n";
  if (!args.flag("quiet"))
    std::cout << "result: " << bt::toString(status) << " after " << tree.tickCount() << " ticks, "
              << bt::toSeconds(clock->now()) << " s of clock; " << *bag << ": " << s.written << " records, "
              << s.dropped << " dropped\n";
  if (!s.error.empty()) return 2;
  return status == bt::NodeStatus::SUCCESS ? 0 : 1;
}

DRONEBEE_REGISTER_COMMAND(Command{{"tree", "record"},
                                  "FILE --bag OUT.bag [--mocks M.json] [--tick-period-ms P] [--max-ticks N] [--tree ID] "
                                  "[--queue N] [--quiet]",
                                  "`tree run` recording tree, transitions, ticks and blackboard into a rosbag", &record});

}  // namespace
}  // namespace dronebee::apps
#endif
