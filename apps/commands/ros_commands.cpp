// `dronebee tree record FILE --bag OUT [--mocks M.json] ...`: `tree run` with the mission recorder
// attached (tree, status changes, ticks, blackboard) writing a rosbag, optionally publishing.
#ifdef DRONEBEE_HAVE_ROS
#include <iostream>

#include "apps/command_registry.hpp"
#include "apps/tree_session.hpp"
#include "bt_core/factory.hpp"
#include "ros/mission_recorder.hpp"

namespace dronebee::apps {
namespace {

int record(const CliArgs& args) {
  args.declare({"mocks", "tick-period-ms", "max-ticks", "tree", "bag", "queue"}, {"quiet"});
  const auto bag = args.value("bag");
  if (!bag) throw CliError("give --bag OUT.bag");
  TreeSession session;
  try {
    session.load(args);
  } catch (const bt::BuildError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  bt::Tree& tree = session.tree;
  ros::RecorderOptions options;
  options.queue_capacity = static_cast<std::size_t>(args.integer("queue", 1 << 16));
  auto recorder = ros::makeBagRecorder(tree, *bag, options);
  bt::NodeStatus status = bt::NodeStatus::RUNNING;
  try {
    status = session.tickUntilDone();
  } catch (const bt::NodeError& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
  if (status == bt::NodeStatus::RUNNING) tree.haltTree();
  recorder->close();
  const ros::RecorderStats s = recorder->stats();
  if (!s.error.empty()) std::cerr << "error: " << s.error << "\n";
  if (!args.flag("quiet"))
    std::cout << "result: " << bt::toString(status) << " after " << tree.tickCount() << " ticks, "
              << bt::toSeconds(session.clock->now()) << " s of clock; " << *bag << ": " << s.written << " records, "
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
