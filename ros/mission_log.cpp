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

#include <algorithm>
#include <cstdlib>
#include <filesystem>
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

// A salvaged message with rosbag::MessageInstance's reading interface.
class SalvagedInstance {
 public:
  explicit SalvagedInstance(const SalvagedMessage& m) : m_(m) {}
  const std::string& getTopic() const { return m_.topic; }
  const std::string& getDataType() const { return m_.datatype; }
  ::ros::Time getTime() const {
    ::ros::Time t;
    t.fromNSec(m_.stamp_ns);
    return t;
  }
  template <class M>
  boost::shared_ptr<M> instantiate() const {
    if (m_.md5sum != "*" && m_.md5sum != ::ros::message_traits::md5sum<M>()) return nullptr;
    auto msg = boost::make_shared<M>();
    try {
      ::ros::serialization::IStream s(reinterpret_cast<std::uint8_t*>(const_cast<char*>(m_.data.data())),
                                      static_cast<std::uint32_t>(m_.data.size()));
      ::ros::serialization::deserialize(s, *msg);
    } catch (const std::exception&) {
      return nullptr;
    }
    return msg;
  }

 private:
  const SalvagedMessage& m_;
};

class LogBuilder {
 public:
  explicit LogBuilder(std::string topic_prefix) : prefix(std::move(topic_prefix)) {}

  template <class Instance>
  void add(const Instance& mi) {
    const std::string& type = mi.getDataType();
    const std::string& topic = mi.getTopic();
    const bt::Nanoseconds t = ns(mi.getTime());
    const double ts = bt::toSeconds(t);
    ++log.topic_counts[topic];
    if (first || t < log.start) log.start = t;
    if (first || t > log.end) log.end = t;
    first = false;
    if (type == "dronebee_msgs/BehaviorTree") {
      auto m = mi.template instantiate<dronebee_msgs::BehaviorTree>();
      if (m && !have_tree) {
        log.tree_xml = m->xml;
        log.tree_hash = m->hash;
        log.tree = parseTreeXml(m->xml);
        if (log.tree.main_tree_id.empty()) log.tree.main_tree_id = m->main_tree_id;
        have_tree = true;
      }
    } else if (type == "dronebee_msgs/StatusChange") {
      if (auto m = mi.template instantiate<dronebee_msgs::StatusChange>())
        log.transitions.push_back(
            {ns(m->stamp), m->tick, m->uid, m->path, m->id, status(m->previous), status(m->current)});
    } else if (type == "dronebee_msgs/TickSummary") {
      if (auto m = mi.template instantiate<dronebee_msgs::TickSummary>())
        log.ticks.push_back({ns(m->stamp), m->tick, status(m->root_status), m->dropped});
    } else if (type == "dronebee_msgs/BlackboardChange") {
      if (auto m = mi.template instantiate<dronebee_msgs::BlackboardChange>()) {
        log.blackboard.push_back({ns(m->stamp), m->tick, m->key, m->type, m->value});
        auto [it, fresh] = bb_numeric.try_emplace(m->key, true);
        it->second = it->second && number(m->value).has_value();
      }
    } else if (type == "dronebee_msgs/ServiceCall") {
      if (auto m = mi.template instantiate<dronebee_msgs::ServiceCall>())
        log.service_calls.push_back({ns(m->stamp), m->tick, m->service, m->caller, m->request, m->response, m->ok != 0,
                                     static_cast<bt::Nanoseconds>(m->latency.toNSec())});
    } else if (type == "dronebee_msgs/LoggerStatus") {
      if (auto m = mi.template instantiate<dronebee_msgs::LoggerStatus>())
        log.logger = LoggerHealth{m->enqueued, m->written, m->dropped, m->queue_capacity, m->queue_high_water};
    } else if (type == "dronebee_msgs/MissionReport") {
      if (auto m = mi.template instantiate<dronebee_msgs::MissionReport>())
        (topic == prefix + "/mission_progress" ? log.progress : log.report) =
            LoggedReport{ns(m->header.stamp), m->outcome, m->summary, m->json};
    } else {
      std::string name = topic;
      const std::string series_prefix = prefix + "/series/";
      if (name.rfind(series_prefix, 0) == 0) name = name.substr(series_prefix.size());
      if (type == "std_msgs/Float64") {
        if (auto m = mi.template instantiate<std_msgs::Float64>()) series.add(name, ts, m->data);
      } else if (type == "std_msgs/Float32") {
        if (auto m = mi.template instantiate<std_msgs::Float32>()) series.add(name, ts, m->data);
      } else if (type == "geometry_msgs/PoseStamped") {
        if (auto m = mi.template instantiate<geometry_msgs::PoseStamped>())
          series.addPosition(name, ts, m->pose.position);
      } else if (type == "nav_msgs/Odometry") {
        if (auto m = mi.template instantiate<nav_msgs::Odometry>()) series.addPosition(name, ts, m->pose.pose.position);
      }
    }
  }

  MissionLog finish(const std::string& path) {
    if (!have_tree)
      throw std::runtime_error(path + ": no " + prefix + "/tree message (dronebee_msgs/BehaviorTree) in the bag");
    for (const auto& w : log.blackboard)
      if (bb_numeric[w.key]) series.add("blackboard/" + w.key, bt::toSeconds(w.stamp), *number(w.value));
    for (const std::string& n : series.order) log.series.push_back(std::move(series.by_name[n]));
    return std::move(log);
  }

  std::string prefix;
  MissionLog log;
  SeriesSet series;
  std::map<std::string, bool> bb_numeric;
  bool have_tree = false;
  bool first = true;
};

}  // namespace

MissionLog readMissionBag(const std::string& path, const std::string& prefix) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(
        path + ": cannot read bag: " + (std::filesystem::exists(path, ec) ? "not a file" : "no such file"));
  std::string problem;
  try {
    rosbag::Bag bag;
    bag.open(path, rosbag::bagmode::Read);
    LogBuilder b(prefix);
    rosbag::View view(bag);
    for (const rosbag::MessageInstance& mi : view) b.add(mi);
    return b.finish(path);
  } catch (const rosbag::BagUnindexedException&) {
    problem = "the bag is not indexed (its writer was killed before closing it)";
  } catch (const rosbag::BagException& e) {
    problem = std::string("rosbag cannot read it (cut short?): ") + e.what();
  }
  // Damaged: read it without its index.
  SalvagedBag salvaged = salvageBag(path);
  salvaged.damage.problem = problem;
  if (salvaged.messages.empty()) throw std::runtime_error(path + ": " + problem + "; no message could be read from it");
  std::stable_sort(salvaged.messages.begin(), salvaged.messages.end(),
                   [](const SalvagedMessage& a, const SalvagedMessage& b) { return a.stamp_ns < b.stamp_ns; });
  LogBuilder b(prefix);
  for (const SalvagedMessage& m : salvaged.messages) b.add(SalvagedInstance(m));
  MissionLog log;
  try {
    log = b.finish(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (" + problem + "; " + repairHint(path) + ")");
  }
  log.damage = salvaged.damage;
  return log;
}

}  // namespace dronebee::ros
