#pragma once
// `dronebee review`: a recorded mission as a person wants it. Everything comes from the bag (the
// tree included), so bags recorded with an older tree review correctly.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ros/mission_log.hpp"

namespace dronebee::ros {

/// One execution of a node: from leaving IDLE to completing (or being halted).
struct NodeRun {
  int node = -1;  // index into MissionLog::tree.nodes
  bt::Nanoseconds start = 0, end = 0;
  bt::NodeStatus result = bt::NodeStatus::RUNNING;  // SUCCESS, FAILURE, IDLE = halted, RUNNING = unfinished
  bt::Nanoseconds running = 0;                      // time spent RUNNING within the run
};

struct NodeStats {
  int runs = 0, successes = 0, failures = 0, halted = 0;
  bt::Nanoseconds running = 0;  // total time RUNNING
};

struct FailureReport {
  bt::Nanoseconds stamp = 0;
  std::uint64_t tick = 0;
  int node = -1;
  std::vector<int> propagated;  // ancestors that failed in the same tick, innermost first
  std::optional<LoggedServiceCall> cause;
};

struct MissionReview {
  bt::NodeStatus result = bt::NodeStatus::IDLE;
  bt::Nanoseconds start = 0, end = 0;
  std::uint64_t ticks = 0;
  std::vector<NodeRun> timeline;  // phases: action leaves and subtrees (+ failed conditions), by start
  std::vector<NodeStats> stats;   // per tree node
  std::vector<FailureReport> failures;
};

MissionReview reviewMission(const MissionLog& log);
void printReview(const MissionLog& log, const MissionReview& review, std::ostream& out);

struct Snapshot {
  bt::Nanoseconds at = 0;
  std::uint64_t tick = 0;
  std::vector<bt::NodeStatus> status;             // per tree node
  std::vector<LoggedBlackboardWrite> blackboard;  // last write of each key at or before `at`, by key
};
/// The tree and blackboard as they were after the last tick at or before `at`.
Snapshot snapshotAt(const MissionLog& log, bt::Nanoseconds at);
void printSnapshot(const MissionLog& log, const Snapshot& snapshot, std::ostream& out);

/// One self-contained HTML page: the tree coloured by status at the moment chosen on a slider
/// (initially `at`, or the URL's #t=SECONDS), blackboard at that moment, timeline, failures and
/// plots of every numeric series. No external resources.
std::string reviewHtml(const MissionLog& log, const MissionReview& review, const std::string& title,
                       std::optional<bt::Nanoseconds> at = std::nullopt);

}  // namespace dronebee::ros
