// `dronebee review FILE.bag [--at T] [--html OUT]`: a recorded mission as a person wants it.
#ifdef DRONEBEE_HAVE_ROS
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "ros/review.hpp"

namespace dronebee::apps {
namespace {

struct ReviewOptions {
  std::string bag;
  double at = 0.0;
  const CLI::Option* at_given = nullptr;
  std::string html;
  std::string topic_prefix = "/dronebee";
};

int review(const ReviewOptions& o) {
  ros::MissionLog log;
  try {
    log = ros::readMissionBag(o.bag, o.topic_prefix);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  }
  const ros::MissionReview r = ros::reviewMission(log);
  std::optional<bt::Nanoseconds> at;
  if (*o.at_given) at = bt::fromSeconds(o.at);
  if (!o.html.empty()) {
    openOutputFile(o.html) << ros::reviewHtml(log, r, o.bag, at);
    std::cout << "wrote " << o.html << "\n";
    return kExitSuccess;
  }
  if (at) {
    ros::printSnapshot(log, ros::snapshotAt(log, *at), std::cout);
    return kExitSuccess;
  }
  std::cout << "Mission review: " << o.bag << "\n";
  ros::printReview(log, r, std::cout);
  // `dronebee run --bag` and dronebee_mission record their harvest summary at the end.
  if (log.report)
    std::cout << log.report->summary;
  else
    std::cout << "\n(no mission report in the bag: recorded by `tree record`, or the run did not end)\n";
  return kExitSuccess;
}

CommandRun defineReview(CLI::App& app) {
  auto o = std::make_shared<ReviewOptions>();
  app.add_option("FILE", o->bag, "the rosbag (FILE.bag)")->required();
  o->at_given = app.add_option("--at", o->at, "the tree and blackboard at this mission time (s)")->default_str("");
  app.add_option("--html", o->html, "write one self-contained HTML page (OUT.html) instead");
  app.add_option("--topic-prefix", o->topic_prefix, "the topics' namespace in the bag");
  return [o] { return review(*o); };
}

DRONEBEE_REGISTER_COMMAND(Command{{"review"},
                                  "timeline, per-node counts and failures of a recorded mission; --at: tree and "
                                  "blackboard at a moment; --html: one self-contained page",
                                  &defineReview});

}  // namespace
}  // namespace dronebee::apps
#endif
