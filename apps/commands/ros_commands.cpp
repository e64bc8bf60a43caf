// `dronebee tree record FILE --bag OUT [--mocks M.json] ...`: `tree run` with the mission recorder
// attached (tree, status changes, ticks, blackboard) writing a rosbag, optionally publishing.
#ifdef DRONEBEE_HAVE_ROS
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/option_checks.hpp"
#include "apps/tree_session.hpp"
#include "bt_core/factory.hpp"
#include "ros/mission_recorder.hpp"

namespace dronebee::apps {
namespace {

struct RecordOptions {
  TreeSessionOptions session;
  std::string bag;
  long long queue = 1 << 16;
  bool quiet = false;
};

int record(const RecordOptions& o) {
  TreeSession session;
  try {
    session.load(o.session);
  } catch (const bt::BuildError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  }
  bt::Tree& tree = session.tree;
  ros::RecorderOptions options;
  options.queue_capacity = static_cast<std::size_t>(o.queue);
  auto recorder = ros::makeBagRecorder(tree, o.bag, options);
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
  if (!o.quiet)
    std::cout << "result: " << bt::toString(status) << " after " << tree.tickCount() << " ticks, "
              << bt::toSeconds(session.clock->now()) << " s of clock; " << o.bag << ": " << s.written << " records, "
              << s.dropped << " dropped\n";
  if (!s.error.empty()) return kExitUsage;
  return status == bt::NodeStatus::SUCCESS ? kExitSuccess : kExitFailure;
}

CommandRun defineRecord(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  addTreeSessionOptions(app, o->session);
  app.add_option("--bag", o->bag, "the rosbag to write (OUT.bag)")->required();
  app.add_option("--queue", o->queue, "records the recorder may hold before it drops")->check(checks::count());
  app.add_flag("--quiet", o->quiet, "no result line");
  return [o] { return record(*o); };
}

DRONEBEE_REGISTER_COMMAND(Command{
    {"tree", "record"}, "`tree run` recording tree, transitions, ticks and blackboard into a rosbag", &defineRecord});

}  // namespace
}  // namespace dronebee::apps
#endif
