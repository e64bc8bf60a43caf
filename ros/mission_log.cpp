#include "ros/mission_log.hpp"

#include <dronebee_msgs/BehaviorTree.h>
#include <dronebee_msgs/BlackboardChange.h>
#include <dronebee_msgs/LoggerStatus.h>
#include <dronebee_msgs/MissionReport.h>
#include <dronebee_msgs/ServiceCall.h>
#include <dronebee_msgs/StatusChange.h>
#include <dronebee_msgs/TickSummary.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/Float32.h>
#include <std_msgs/Float64.h>

#include <cstdlib>
#include <stdexcept>

namespace dronebee::ros {
namespace {

bt::Nanoseconds ns(const ::ros::Time& t) {
  return static_cast<bt::Nanoseconds>(t.toNSec());
}
bt::NodeStatus status(std::uint8_t s) {
  return s <= 4 ? static_cast<bt::NodeStatus>(s) : bt::NodeStatus::IDLE;
}

std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

struct SeriesSet {
  std::map<std::string, Series> by_name;
  std::vector<std::string> order;
  void add(const std::string& name, double t, double v) {
    auto [it, fresh] = by_name.try_emplace(name);
    if (fresh) {
      it->second.name = name;
      order.push_back(name);
    }
    it->second.points.emplace_back(t, v);
  }
  void addPosition(const std::string& name, double t, const geometry_msgs::Point& p) {
    add(name + ".x", t, p.x);
    add(name + ".y", t, p.y);
    add(name + ".z", t, p.z);
  }
};

}  // namespace

MissionLog readMissionBag(const std::string& path, const std::string& prefix) {
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagUnindexedException&) {
    throw std::runtime_error(path + ": the bag is not indexed (was the recorder killed?): run `rosbag reindex " + path +
                             "` first");
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot read bag: " + e.what());
  }
  MissionLog log;
  SeriesSet series;
  std::map<std::string, bool> bb_numeric;
  bool have_tree = false;
  bool first = true;
  rosbag::View view(bag);
  for (const rosbag::MessageInstance& mi : view) {
    const std::string& type = mi.getDataType();
    const std::string& topic = mi.getTopic();
    const bt::Nanoseconds t = ns(mi.getTime());
    const double ts = bt::toSeconds(t);
    ++log.topic_counts[topic];
    if (first || t < log.start) log.start = t;
    if (first || t > log.end) log.end = t;
    first = false;
    if (type == "dronebee_msgs/BehaviorTree") {
      auto m = mi.instantiate<dronebee_msgs::BehaviorTree>();
      if (m && !have_tree) {
        log.tree_xml = m->xml;
        log.tree_hash = m->hash;
        log.tree = parseTreeXml(m->xml);
        if (log.tree.main_tree_id.empty()) log.tree.main_tree_id = m->main_tree_id;
        have_tree = true;
      }
    } else if (type == "dronebee_msgs/StatusChange") {
      if (auto m = mi.instantiate<dronebee_msgs::StatusChange>())
        log.transitions.push_back(
            {ns(m->stamp), m->tick, m->uid, m->path, m->id, status(m->previous), status(m->current)});
    } else if (type == "dronebee_msgs/TickSummary") {
      if (auto m = mi.instantiate<dronebee_msgs::TickSummary>())
        log.ticks.push_back({ns(m->stamp), m->tick, status(m->root_status), m->dropped});
    } else if (type == "dronebee_msgs/BlackboardChange") {
      if (auto m = mi.instantiate<dronebee_msgs::BlackboardChange>()) {
        log.blackboard.push_back({ns(m->stamp), m->tick, m->key, m->type, m->value});
        auto [it, fresh] = bb_numeric.try_emplace(m->key, true);
        it->second = it->second && number(m->value).has_value();
      }
    } else if (type == "dronebee_msgs/ServiceCall") {
      if (auto m = mi.instantiate<dronebee_msgs::ServiceCall>())
        log.service_calls.push_back({ns(m->stamp), m->tick, m->service, m->caller, m->request, m->response, m->ok != 0,
                                     static_cast<bt::Nanoseconds>(m->latency.toNSec())});
    } else if (type == "dronebee_msgs/LoggerStatus") {
      if (auto m = mi.instantiate<dronebee_msgs::LoggerStatus>())
        log.logger = LoggerHealth{m->enqueued, m->written, m->dropped, m->queue_capacity, m->queue_high_water};
    } else if (type == "dronebee_msgs/MissionReport") {
      if (auto m = mi.instantiate<dronebee_msgs::MissionReport>())
        log.report = LoggedReport{ns(m->header.stamp), m->outcome, m->summary, m->json};
    } else {
      std::string name = topic;
      const std::string series_prefix = prefix + "/series/";
      if (name.rfind(series_prefix, 0) == 0) name = name.substr(series_prefix.size());
      if (type == "std_msgs/Float64") {
        if (auto m = mi.instantiate<std_msgs::Float64>()) series.add(name, ts, m->data);
      } else if (type == "std_msgs/Float32") {
        if (auto m = mi.instantiate<std_msgs::Float32>()) series.add(name, ts, m->data);
      } else if (type == "geometry_msgs/PoseStamped") {
        if (auto m = mi.instantiate<geometry_msgs::PoseStamped>()) series.addPosition(name, ts, m->pose.position);
      } else if (type == "nav_msgs/Odometry") {
        if (auto m = mi.instantiate<nav_msgs::Odometry>()) series.addPosition(name, ts, m->pose.pose.position);
      }
    }
  }
  if (!have_tree)
    throw std::runtime_error(path + ": no " + prefix + "/tree message (dronebee_msgs/BehaviorTree) in the bag");
  for (const auto& w : log.blackboard)
    if (bb_numeric[w.key]) series.add("blackboard/" + w.key, bt::toSeconds(w.stamp), *number(w.value));
  for (const std::string& n : series.order) log.series.push_back(std::move(series.by_name[n]));
  return log;
}

}  // namespace dronebee::ros
