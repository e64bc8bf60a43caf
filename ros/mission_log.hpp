#pragma once
// A recorded mission read back from a bag (written by MissionRecorder, or by `rosbag record` of
// the /dronebee topics): the tree as it was, every status change, tick, blackboard write, service
// call, numeric series, and logger health. ROS-free header; rosbag is used inside.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bt_core/clock.hpp"
#include "bt_core/status.hpp"
#include "ros/bag_salvage.hpp"
#include "ros/tree_xml.hpp"

namespace dronebee::ros {

struct LoggedTransition {
  bt::Nanoseconds stamp = 0;
  std::uint64_t tick = 0;
  std::uint16_t uid = 0;
  std::string path;
  std::string id;
  bt::NodeStatus previous = bt::NodeStatus::IDLE;
  bt::NodeStatus current = bt::NodeStatus::IDLE;
};

struct LoggedTick {
  bt::Nanoseconds stamp = 0;
  std::uint64_t tick = 0;
  bt::NodeStatus root = bt::NodeStatus::IDLE;
  std::uint64_t dropped = 0;
};

struct LoggedBlackboardWrite {
  bt::Nanoseconds stamp = 0;
  std::uint64_t tick = 0;
  std::string key, type, value;
};

struct LoggedServiceCall {
  bt::Nanoseconds stamp = 0;
  std::uint64_t tick = 0;
  std::string service, caller, request, response;
  bool ok = true;
  bt::Nanoseconds latency = 0;
};

struct Series {
  std::string name;                               // topic or blackboard key (x, y, z suffixes for positions)
  std::vector<std::pair<double, double>> points;  // (seconds, value)
};

struct LoggerHealth {
  std::uint64_t enqueued = 0, written = 0, dropped = 0, capacity = 0, high_water = 0;
};

/// The mission's end as `dronebee run` / dronebee_mission reported it (dronebee_msgs/MissionReport).
struct LoggedReport {
  bt::Nanoseconds stamp = 0;
  std::string outcome, summary, json;
};

struct MissionLog {
  std::string tree_xml;
  std::string tree_hash;
  TreeDescription tree;
  std::vector<LoggedTransition> transitions;  // in bag order
  std::vector<LoggedTick> ticks;
  std::vector<LoggedBlackboardWrite> blackboard;
  std::vector<LoggedServiceCall> service_calls;
  std::vector<Series> series;
  std::optional<LoggerHealth> logger;    // the last LoggerStatus
  std::optional<LoggedReport> report;    // the last MissionReport on /mission_report (the run's end)
  std::optional<LoggedReport> progress;  // the last one on /mission_progress (during the flight)
  std::map<std::string, std::uint64_t> topic_counts;
  bt::Nanoseconds start = 0, end = 0;
  /// Set when the bag was damaged (not indexed, or cut short) and was read without its index:
  /// what was read and what was lost (bag_salvage.hpp).
  std::optional<BagDamage> damage;
};

/// Reads a bag. A damaged one (no index: its writer was killed; or cut short) is read without
/// its index, chunk by chunk, and `damage` says so. Throws std::runtime_error (with the path) when
/// the file cannot be read, is no bag, or holds no tree (a damaged one: with repairHint()).
MissionLog readMissionBag(const std::string& path, const std::string& topic_prefix = "/dronebee");

}  // namespace dronebee::ros
