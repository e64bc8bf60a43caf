#include "ros/mission_recorder.hpp"

#include <dronebee_msgs/BehaviorTree.h>
#include <dronebee_msgs/BlackboardChange.h>
#include <dronebee_msgs/LoggerStatus.h>
#include <dronebee_msgs/MissionReport.h>
#include <dronebee_msgs/ServiceCall.h>
#include <dronebee_msgs/StatusChange.h>
#include <dronebee_msgs/TickSummary.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <std_msgs/Float64.h>

#include <atomic>
#include <limits>
#include <map>
#include <thread>
#include <variant>

#include "bt_core/blackboard.hpp"
#include "ros/bounded_queue.hpp"
#include "ros/msg_conversions.hpp"
#include "ros/tree_xml.hpp"

namespace dronebee::ros {
namespace {

using Payload = std::variant<dronebee_msgs::BehaviorTree, dronebee_msgs::StatusChange, dronebee_msgs::TickSummary,
                             dronebee_msgs::BlackboardChange, dronebee_msgs::ServiceCall, dronebee_msgs::LoggerStatus,
                             std_msgs::Float64, geometry_msgs::PoseStamped, nav_msgs::Odometry,
                             visualization_msgs::MarkerArray, dronebee_msgs::FruitDetections,
                             dronebee_msgs::AttitudeCommand, sensor_msgs::BatteryState, dronebee_msgs::MissionReport>;

// Recorded into the bag but never published: the control link publishes this topic itself.
bool bagOnly(const std::string& topic) {
  return topic == "/command/attitude";
}

struct Record {
  std::string topic;  // relative to the prefix, e.g. "/status_change"
  bt::Nanoseconds stamp = 0;
  Payload msg;
};

::ros::Time rosTime(bt::Nanoseconds ns) {
  ::ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns < 0 ? 0 : ns));
  return t;
}
// rosbag refuses times below TIME_MIN (0.000000001): a mission starting at clock 0 is shifted by 1 ns
// in the bag's index only; the message fields keep the exact stamp.
::ros::Time bagTime(bt::Nanoseconds ns) {
  return std::max(rosTime(ns), ::ros::TIME_MIN);
}

}  // namespace

struct MissionRecorder::Impl {
  explicit Impl(RecorderOptions o) : options(std::move(o)), queue(options.queue_capacity) {}

  RecorderOptions options;
  BoundedQueue<Record> queue;
  std::atomic<bool> closed{false};
  std::atomic<std::uint64_t> tick{0};
  std::atomic<std::uint64_t> written{0};
  // tick-thread-only counters
  std::uint32_t changes_this_tick = 0;
  std::uint32_t writes_this_tick = 0;
  bt::Nanoseconds last_status_stamp = 0;

  mutable std::mutex mutex;  // guards error, and signals `written` progress
  mutable std::condition_variable progress;
  std::string error;
  std::thread writer;

  // writer-thread state
  std::unique_ptr<rosbag::Bag> bag;
  bool chunk_open = false;  // the bag's chunk being filled (rosbag never closes one itself here)
  bt::Nanoseconds chunk_first = 0;
  std::uint64_t chunk_bytes = 0;
  std::atomic<std::uint64_t> chunks{0};
  std::unique_ptr<::ros::NodeHandle> nh;
  std::map<std::string, ::ros::Publisher> publishers;

  void push(std::string topic, bt::Nanoseconds stamp, Payload msg) {
    if (closed.load(std::memory_order_relaxed)) return;
    queue.tryPush(Record{std::move(topic), stamp, std::move(msg)});
  }

  void fail(const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex);
    if (error.empty()) error = what;
  }

  dronebee_msgs::LoggerStatus status(bt::Nanoseconds stamp) const {
    dronebee_msgs::LoggerStatus s;
    s.stamp = rosTime(stamp);
    s.enqueued = queue.accepted();
    s.written = written.load();
    s.dropped = queue.dropped();
    s.queue_capacity = queue.capacity();
    s.queue_high_water = queue.highWater();
    return s;
  }

  void openSinks() {
    if (!options.bag_path.empty()) {
      try {
        bag = std::make_unique<rosbag::Bag>();
        bag->open(options.bag_path, rosbag::bagmode::Write);
        bag->setChunkThreshold(kNeverCloses);
        using C = RecorderOptions::Compression;
        bag->setCompression(options.compression == C::LZ4   ? rosbag::compression::LZ4
                            : options.compression == C::BZ2 ? rosbag::compression::BZ2
                                                            : rosbag::compression::Uncompressed);
      } catch (const std::exception& e) {
        bag.reset();
        fail("cannot write bag " + options.bag_path + ": " + e.what());
      }
    }
    if (options.publish) {
      if (!::ros::isInitialized()) {
        fail("publishing needs ros::init() in this process; topics disabled");
        return;
      }
      nh = std::make_unique<::ros::NodeHandle>();
      publisher<dronebee_msgs::BehaviorTree>("/tree");
      publisher<dronebee_msgs::StatusChange>("/status_change");
      publisher<dronebee_msgs::TickSummary>("/tick");
      publisher<dronebee_msgs::BlackboardChange>("/blackboard");
      publisher<dronebee_msgs::ServiceCall>("/service_call");
      publisher<dronebee_msgs::LoggerStatus>("/logger");
      if (options.wait_for_subscribers > 0) {
        const ::ros::WallTime deadline = ::ros::WallTime::now() + ::ros::WallDuration(options.subscriber_wait_s);
        auto missing = [&] {
          for (const std::string& t : options.subscriber_topics) {
            auto it = publishers.find(t);
            if (it != publishers.end() && it->second.getNumSubscribers() < options.wait_for_subscribers) return true;
          }
          return false;
        };
        while (missing() && ::ros::WallTime::now() < deadline && ::ros::ok()) ::ros::WallDuration(0.01).sleep();
      }
    }
  }

  template <class M>
  ::ros::Publisher& publisher(const std::string& topic) {
    auto it = publishers.find(topic);
    if (it == publishers.end()) {
      const bool latch =
          topic == "/tree" || topic == "/logger" || topic == "/mission_report" || topic == "/mission_progress";
      it = publishers.emplace(topic, nh->advertise<M>(options.topic_prefix + topic, options.publisher_queue, latch))
               .first;
    }
    return it->second;
  }

  // rosbag closes the open chunk whenever its threshold is set: the threshold is `never`, and
  // setting it again is how the recorder ends a chunk.
  static constexpr std::uint32_t kNeverCloses = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::uint64_t kRecordOverhead = 46;  // a message record's header and lengths

  void closeChunk() {
    try {
      bag->setChunkThreshold(kNeverCloses);
      chunks.fetch_add(1);
    } catch (const std::exception& e) {
      fail(std::string("bag write failed: ") + e.what());
      bag.reset();
    }
    chunk_open = false;
    chunk_bytes = 0;
  }

  template <class M>
  void writeToBag(const std::string& topic, bt::Nanoseconds stamp, const M& msg) {
    chunk_bytes += ::ros::serialization::serializationLength(msg) + kRecordOverhead;
    if (!chunk_open) {
      chunk_open = true;
      chunk_first = stamp;
    }
    try {
      bag->write(options.topic_prefix + topic, bagTime(stamp), msg);
    } catch (const std::exception& e) {
      fail(std::string("bag write failed: ") + e.what());
      bag.reset();
      return;
    }
    if (chunk_bytes >= options.bag_chunk_bytes || stamp - chunk_first >= options.bag_chunk_period) closeChunk();
  }

  void write(const Record& r) {
    std::visit(
        [&](const auto& msg) {
          using M = std::decay_t<decltype(msg)>;
          if (bag) writeToBag(r.topic, r.stamp, msg);
          if (nh && !bagOnly(r.topic)) publisher<M>(r.topic).publish(msg);
        },
        r.msg);
    if (options.after_write) options.after_write(options.topic_prefix + r.topic, r.stamp);
  }

  void run() {
    openSinks();
    std::deque<Record> batch;
    bt::Nanoseconds last = 0;
    for (;;) {
      using Pop = BoundedQueue<Record>::Pop;
      const Pop got = bag && chunk_open && options.bag_chunk_idle.count() > 0
                          ? queue.popAllFor(batch, options.bag_chunk_idle)
                          : (queue.popAll(batch) ? Pop::kItems : Pop::kClosed);
      if (got == Pop::kClosed) break;
      if (got == Pop::kTimeout) {  // idle with records in memory: end the chunk
        closeChunk();
        continue;
      }
      for (const Record& r : batch) {
        write(r);
        last = std::max(last, r.stamp);
        written.fetch_add(1);
      }
      batch.clear();
      { std::lock_guard<std::mutex> lock(mutex); }  // no lost wake-up for drain()
      progress.notify_all();
    }
    write(Record{"/logger", last, status(last)});
    if (bag) {
      try {
        bag->close();
        if (chunk_open) chunks.fetch_add(1);
      } catch (const std::exception& e) {
        fail(std::string("bag close failed: ") + e.what());
      }
    }
    // Publishers stay advertised until the recorder is destroyed: roscpp drops what it has not
    // sent yet when the last handle of a topic goes.
    progress.notify_all();
  }
};

MissionRecorder::MissionRecorder(bt::Tree& tree, RecorderOptions options)
    : impl_(std::make_shared<Impl>(std::move(options))), tree_(&tree) {
  dronebee_msgs::BehaviorTree t;
  const bt::Nanoseconds now = tree.clock().now();
  t.header.stamp = rosTime(now);
  t.header.frame_id = "";
  t.main_tree_id = tree.mainTreeId();
  t.xml = instantiatedTreeXml(tree);
  t.hash = fnv1aHex(t.xml);
  t.node_count = static_cast<std::uint32_t>(tree.nodes().size());
  impl_->last_status_stamp = now;
  impl_->push("/tree", now, std::move(t));
  impl_->writer = std::thread([impl = impl_.get()] { impl->run(); });
  tree.addObserver(*this);
  if (impl_->options.log_blackboard) {
    std::weak_ptr<Impl> weak = impl_;  // the tree keeps the callback after we are gone
    tree.addBlackboardWriteCallback([weak](const bt::Entry& e) {
      auto impl = weak.lock();
      if (!impl || impl->closed.load(std::memory_order_relaxed)) return;
      dronebee_msgs::BlackboardChange m;
      m.stamp = rosTime(e.stamp());
      m.tick = impl->tick.load(std::memory_order_relaxed);
      m.sequence = e.sequence();
      m.key = e.key();
      m.type = e.type().name;
      m.value = e.toText();
      ++impl->writes_this_tick;
      impl->push("/blackboard", e.stamp(), std::move(m));
    });
  }
}

MissionRecorder::~MissionRecorder() {
  close();
}

void MissionRecorder::close() {
  if (impl_->closed.exchange(true)) return;
  if (tree_) tree_->removeObserver(*this);
  tree_ = nullptr;
  impl_->queue.close();
  if (impl_->writer.joinable()) impl_->writer.join();
}

void MissionRecorder::onTickStart(std::uint64_t tick, bt::Nanoseconds) {
  impl_->tick.store(tick, std::memory_order_relaxed);
  impl_->changes_this_tick = 0;
  impl_->writes_this_tick = 0;
}

void MissionRecorder::onStatusChange(const bt::StatusChange& c) {
  dronebee_msgs::StatusChange m;
  m.stamp = rosTime(c.stamp);
  m.tick = c.tick;
  m.uid = c.node.uid();
  m.path = c.node.path();
  m.id = c.node.registrationId();
  m.name = c.node.name();
  m.previous = static_cast<std::uint8_t>(c.previous);
  m.current = static_cast<std::uint8_t>(c.current);
  ++impl_->changes_this_tick;
  impl_->push("/status_change", c.stamp, std::move(m));
}

void MissionRecorder::onTickEnd(std::uint64_t tick, bt::Nanoseconds stamp, bt::NodeStatus root) {
  if (impl_->options.log_tick_summaries) {
    dronebee_msgs::TickSummary m;
    m.stamp = rosTime(stamp);
    m.tick = tick;
    m.root_status = static_cast<std::uint8_t>(root);
    m.status_changes = impl_->changes_this_tick;
    m.blackboard_writes = impl_->writes_this_tick;
    m.dropped = impl_->queue.dropped();
    impl_->push("/tick", stamp, m);
  }
  if (stamp - impl_->last_status_stamp >= bt::kNanosPerSecond) {
    impl_->last_status_stamp = stamp;
    impl_->push("/logger", stamp, impl_->status(stamp));
  }
}

void MissionRecorder::logServiceCall(services::ServiceCallRecord r) {
  dronebee_msgs::ServiceCall m;
  m.stamp = rosTime(r.stamp);
  m.tick = impl_->tick.load(std::memory_order_relaxed);
  m.service = std::move(r.service);
  m.caller = std::move(r.caller);
  m.request = std::move(r.request);
  m.response = std::move(r.response);
  m.ok = r.ok;
  m.latency.fromNSec(r.latency);
  impl_->push("/service_call", r.stamp, std::move(m));
}

void MissionRecorder::logSample(const std::string& name, bt::Nanoseconds stamp, double value) {
  std_msgs::Float64 m;
  m.data = value;
  impl_->push("/series/" + name, stamp, m);
}

void MissionRecorder::logPose(const std::string& name, bt::Nanoseconds stamp, const services::Pose& pose) {
  impl_->push("/vehicle/" + name, stamp, toPoseMsg(stamp, pose));
}

void MissionRecorder::logOdometry(bt::Nanoseconds stamp, const services::LocalizationEstimate& estimate) {
  impl_->push("/odometry", stamp, toOdometry(estimate, stamp));
}

void MissionRecorder::logFruitMap(bt::Nanoseconds stamp, const std::vector<services::FruitInstance>& fruit) {
  impl_->push("/fruit_map", stamp, toMarkers(fruit, stamp));
}

void MissionRecorder::logDetections(bt::Nanoseconds stamp, const std::vector<services::FruitDetection>& detections,
                                    const std::string& detector) {
  impl_->push("/detections", stamp, toMsg(detections, stamp, detector));
}

void MissionRecorder::logCommand(bt::Nanoseconds stamp, const services::AttitudeCommand& command, bool valid,
                                 bool armed) {
  auto m = toMsg(command, valid, armed);
  m.header.stamp = rosTime(stamp);
  impl_->push("/command/attitude", stamp, std::move(m));
}

namespace {
/// The final report and the reports so far share one message type.
dronebee_msgs::MissionReport reportMsg(bt::Nanoseconds stamp, const std::string& outcome, const std::string& summary,
                                       const std::string& json) {
  dronebee_msgs::MissionReport m;
  m.header.stamp = rosTime(stamp);
  m.outcome = outcome;
  m.summary = summary;
  m.json = json;
  return m;
}
}  // namespace

void MissionRecorder::logBattery(bt::Nanoseconds stamp, const services::BatteryState& battery) {
  auto m = toMsg(battery);
  m.header.stamp = rosTime(stamp);
  impl_->push("/battery", stamp, std::move(m));
}

void MissionRecorder::logReport(bt::Nanoseconds stamp, const std::string& outcome, const std::string& summary,
                                const std::string& json) {
  impl_->push("/mission_report", stamp, reportMsg(stamp, outcome, summary, json));
}

void MissionRecorder::logProgress(bt::Nanoseconds stamp, const std::string& outcome, const std::string& summary,
                                  const std::string& json) {
  impl_->push("/mission_progress", stamp, reportMsg(stamp, outcome, summary, json));
}

RecorderStats MissionRecorder::stats() const {
  RecorderStats s;
  s.enqueued = impl_->queue.accepted();
  s.written = impl_->written.load();
  s.dropped = impl_->queue.dropped();
  s.capacity = impl_->queue.capacity();
  s.high_water = impl_->queue.highWater();
  s.chunks = impl_->chunks.load();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  s.error = impl_->error;
  return s;
}

bool MissionRecorder::drain(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->progress.wait_for(lock, timeout, [&] { return impl_->written.load() >= impl_->queue.accepted(); });
}

std::unique_ptr<MissionRecorder> makeBagRecorder(bt::Tree& tree, const std::string& bag_path, RecorderOptions options) {
  options.bag_path = bag_path;
  return std::make_unique<MissionRecorder>(tree, std::move(options));
}

}  // namespace dronebee::ros
