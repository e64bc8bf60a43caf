// `dronebee review FILE.bag [--at T] [--html OUT] [--recover OUT.bag]`: a recorded mission as a
// person wants it. A damaged bag (its writer killed, or the file cut short) is reviewed as far as
// it can be read, with a warning that says what was lost and how to repair the file.
#ifdef DRONEBEE_HAVE_ROS
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "ros/bag_salvage.hpp"
#include "ros/review.hpp"

namespace dronebee::apps {
namespace {

struct ReviewOptions {
  std::string bag;
  std::string recover;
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
  int done = kExitSuccess;
  if (log.damage) {
    const ros::BagDamage& d = *log.damage;
    char last[32];
    std::snprintf(last, sizeof last, "%.3f", static_cast<double>(d.last_stamp_ns) * 1e-9);
    std::cerr << "warning: " << o.bag << ": " << d.problem << "; read without its index: " << d.chunks
              << " whole chunks" << (d.open_chunks ? " and the unfinished last one" : "") << ", " << d.messages
              << " messages, up to " << last << " s of clock";
    if (d.lost_chunks || d.readable_bytes < d.file_bytes)
      std::cerr << "; lost: " << (d.lost_chunks ? "the last chunk (unfinished or cut short, compressed), " : "")
                << (d.file_bytes - d.readable_bytes) << " of " << d.file_bytes << " bytes at the end";
    std::cerr << "\n  " << ros::repairHint(o.bag) << "\n";
    done = kExitDamagedBag;
  }
  if (!o.recover.empty()) {
    if (!log.damage) {
      std::cout << o.bag << " is intact (indexed): nothing to recover, " << o.recover << " not written\n";
    } else {
      try {
        const ros::SalvagedBag salvaged = ros::salvageBag(o.bag);
        ros::writeSalvagedBag(salvaged, o.recover);
        std::cout << "wrote " << o.recover << ": " << salvaged.messages.size() << " messages of " << o.bag
                  << ", indexed\n";
        done = kExitSuccess;
      } catch (const std::exception& e) {
        std::cerr << "error: --recover: " << e.what() << "\n";
        return kExitUsage;
      }
    }
  }
  const ros::MissionReview r = ros::reviewMission(log);
  std::optional<bt::Nanoseconds> at;
  if (*o.at_given) at = bt::fromSeconds(o.at);
  if (!o.html.empty()) {
    openOutputFile(o.html) << ros::reviewHtml(log, r, o.bag, at);
    std::cout << "wrote " << o.html << "\n";
    return done;
  }
  if (at) {
    ros::printSnapshot(log, ros::snapshotAt(log, *at), std::cout);
    return done;
  }
  std::cout << "Mission review: " << o.bag << "\n";
  if (log.damage) std::cout << "bag damaged (" << log.damage->problem << "): reviewed as far as it could be read\n";
  ros::printReview(log, r, std::cout);
  // `dronebee run --bag` and dronebee_mission record their harvest summary at the end, and the
  // report so far once a second during the flight.
  if (log.report) {
    std::cout << log.report->summary;
  } else if (log.progress) {
    char at_s[32];
    std::snprintf(at_s, sizeof at_s, "%.1f", bt::toSeconds(log.progress->stamp));
    std::cout << "\n(the run did not end: no final mission report in the bag; the last progress report, at " << at_s
              << " s, as the drone saw it, without the simulator's truth)\n"
              << log.progress->summary;
  } else {
    std::cout << "\n(no mission report in the bag: recorded by `tree record`, or the run did not end)\n";
  }
  return done;
}

CommandRun defineReview(CLI::App& app) {
  auto o = std::make_shared<ReviewOptions>();
  app.add_option("FILE", o->bag, "the rosbag (FILE.bag)")->required();
  o->at_given = app.add_option("--at", o->at, "the tree and blackboard at this mission time (s)")->default_str("");
  app.add_option("--html", o->html, "write one self-contained HTML page (OUT.html) instead");
  app.add_option("--topic-prefix", o->topic_prefix, "the topics' namespace in the bag");
  app.add_option("--recover", o->recover,
                 "a damaged bag (not indexed, or cut short): write what it holds into a new, indexed bag "
                 "(OUT.bag), then review");
  return [o] { return review(*o); };
}

DRONEBEE_REGISTER_COMMAND(Command{{"review"},
                                  "timeline, per-node counts and failures of a recorded mission; --at: tree and "
                                  "blackboard at a moment; --html: one self-contained page",
                                  &defineReview});

}  // namespace
}  // namespace dronebee::apps
#endif
