// `dronebee review FILE.bag [--at T] [--html OUT]`: a recorded mission as a person wants it.
#ifdef DRONEBEE_HAVE_ROS
#include <fstream>
#include <iostream>

#include "apps/command_registry.hpp"
#include "ros/review.hpp"

namespace dronebee::apps {
namespace {

int review(const CliArgs& args) {
  args.declare({"at", "html", "topic-prefix"}, {});
  if (args.positionals().size() != 1) throw CliError("give exactly one bag file");
  const std::string& bag = args.positionals()[0];
  ros::MissionLog log;
  try {
    log = ros::readMissionBag(bag, args.valueOr("topic-prefix", "/dronebee"));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const ros::MissionReview r = ros::reviewMission(log);
  std::optional<bt::Nanoseconds> at;
  if (args.value("at")) at = bt::fromSeconds(args.number("at", 0.0));
  if (auto out = args.value("html")) {
    openOutputFile(*out) << ros::reviewHtml(log, r, bag, at);
    std::cout << "wrote " << *out << "\n";
    return 0;
  }
  if (at) {
    ros::printSnapshot(log, ros::snapshotAt(log, *at), std::cout);
    return 0;
  }
  std::cout << "Mission review: " << bag << "\n";
  ros::printReview(log, r, std::cout);
  // `dronebee run --bag` and dronebee_mission record their harvest summary at the end.
  if (log.report) std::cout << log.report->summary;
  else std::cout << "\n(no mission report in the bag: recorded by `tree record`, or the run did not end)\n";
  return 0;
}

DRONEBEE_REGISTER_COMMAND(Command{{"review"}, "FILE.bag [--at SECONDS] [--html OUT.html] [--topic-prefix /dronebee]",
                                  "timeline, per-node counts and failures of a recorded mission; --at: tree and "
                                  "blackboard at a moment; --html: one self-contained page",
                                  &review});

}  // namespace
}  // namespace dronebee::apps
#endif
