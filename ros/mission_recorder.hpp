#pragma once
// Records a mission without disturbing it. A MissionRecorder watches a tree (status changes, tick
// ends, blackboard writes) and takes service calls and numeric samples; each event becomes a
// dronebee_msgs message on the caller's thread and goes into a bounded queue; the recorder's own
// thread writes the queue to a rosbag (rosbag C++ API, no master needed) and/or publishes it on
// topics. A full queue drops and counts; a slow disk or a missing master never slows a tick.
// Stamps are the tree's clock (sim time in simulation). This header includes no ROS header.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bt_core/observer.hpp"
#include "bt_core/tree.hpp"
#include "services/attitude_command.hpp"
#include "services/battery_state.hpp"
#include "services/fruit_detector.hpp"
#include "services/fruit_map.hpp"
#include "services/geometry.hpp"
#include "services/localization.hpp"
#include "services/service_call_logger.hpp"

namespace dronebee::ros {

struct RecorderOptions {
  /// Write a bag here (empty: no bag). Opened on the writer thread; failures show in stats().error.
  std::string bag_path;
  enum class Compression { None, LZ4, BZ2 } compression = Compression::LZ4;
  /// What a crash (SIGKILL, power loss) can lose at most is the chunk being filled: every
  /// complete chunk survives (`rosbag reindex`, `dronebee review`). A chunk is closed when it holds
  /// bag_chunk_bytes (serialized, before compression), when its records span bag_chunk_period of
  /// their clock (sim time in simulation: a killed run loses at most that much of the mission),
  /// or when the writer has had nothing to write for bag_chunk_idle (wall time: a stalled or
  /// paused mission does not keep its last records in memory).
  std::uint32_t bag_chunk_bytes = 128 * 1024;
  bt::Nanoseconds bag_chunk_period = bt::kNanosPerSecond;
  std::chrono::milliseconds bag_chunk_idle{1000};
  /// Publish on topics as well. The process must have called ros::init(); advertising and
  /// publishing happen on the writer thread only.
  bool publish = false;
  std::string topic_prefix = "/dronebee";
  /// roscpp's outgoing queue per topic: a burst larger than this drops the oldest messages.
  std::uint32_t publisher_queue = 10000;
  std::size_t queue_capacity = 1u << 16;
  bool log_blackboard = true;
  bool log_tick_summaries = true;
  /// Before publishing, the writer thread waits (at most subscriber_wait_s of wall time) for this
  /// many subscribers on each of `subscriber_topics` (relative to the prefix); records queue up
  /// meanwhile. The standard topics are all advertised before that wait.
  unsigned wait_for_subscribers = 0;
  std::vector<std::string> subscriber_topics{"/status_change"};
  double subscriber_wait_s = 5.0;
  /// Called on the writer thread after each record was written (tests: a deliberately slow sink).
  std::function<void(const std::string& topic, bt::Nanoseconds stamp)> after_write;
};

struct RecorderStats {
  std::uint64_t enqueued = 0;  // accepted by the queue
  std::uint64_t written = 0;   // handed to bag/topics
  std::uint64_t dropped = 0;   // refused: queue full (or recorder closed)
  std::uint64_t capacity = 0;
  std::uint64_t high_water = 0;
  std::uint64_t chunks = 0;  // bag chunks closed so far
  std::string error;         // first bag/ROS error, empty when none
};

class MissionRecorder final : public bt::TreeObserver, public services::ServiceCallLogger {
 public:
  /// Attaches to `tree` (observer + blackboard hook) and queues the tree message. The tree must
  /// outlive the recorder, or close() must be called first.
  MissionRecorder(bt::Tree& tree, RecorderOptions options);
  ~MissionRecorder() override;
  MissionRecorder(const MissionRecorder&) = delete;
  MissionRecorder& operator=(const MissionRecorder&) = delete;

  void onTickStart(std::uint64_t tick, bt::Nanoseconds stamp) override;
  void onStatusChange(const bt::StatusChange& change) override;
  void onTickEnd(std::uint64_t tick, bt::Nanoseconds stamp, bt::NodeStatus root) override;

  /// services::ServiceCallLogger: from any thread, never blocks.
  void logServiceCall(services::ServiceCallRecord record) override;
  /// A numeric series (battery, thrust, position error...): std_msgs/Float64 on
  /// <prefix>/series/<name>, bag time = stamp. From any thread, never blocks.
  void logSample(const std::string& name, bt::Nanoseconds stamp, double value);

  // The vehicle, in standard messages (from any thread, never block; converted on the caller's
  // thread). Topics relative to the prefix:
  /// geometry_msgs/PoseStamped on /vehicle/<name> ("true_pose", "estimated_pose").
  void logPose(const std::string& name, bt::Nanoseconds stamp, const services::Pose& pose);
  /// nav_msgs/Odometry on /odometry (pose in world, twist in body).
  void logOdometry(bt::Nanoseconds stamp, const services::LocalizationEstimate& estimate);
  /// visualization_msgs/MarkerArray on /fruit_map (every instance, tentative ones included).
  void logFruitMap(bt::Nanoseconds stamp, const std::vector<services::FruitInstance>& fruit);
  /// dronebee_msgs/FruitDetections on /detections (stamp = the image's capture time).
  void logDetections(bt::Nanoseconds stamp, const std::vector<services::FruitDetection>& detections,
                     const std::string& detector);
  /// dronebee_msgs/AttitudeCommand on /command/attitude: written to the bag only, never
  /// published (that topic is the control link's, see ros/nodes/topics.hpp).
  void logCommand(bt::Nanoseconds stamp, const services::AttitudeCommand& command, bool valid, bool armed);
  /// sensor_msgs/BatteryState on /battery.
  void logBattery(bt::Nanoseconds stamp, const services::BatteryState& battery);
  /// dronebee_msgs/MissionReport on /mission_report (latched): the harvest summary as printed
  /// and the JSON report.
  void logReport(bt::Nanoseconds stamp, const std::string& outcome, const std::string& summary,
                 const std::string& json);
  /// dronebee_msgs/MissionReport on /mission_progress (latched): the report so far, recorded
  /// during the flight (ProgressReport, ros/progress_report.hpp), so that a run that never got to
  /// logReport() still has one in its bag.
  void logProgress(bt::Nanoseconds stamp, const std::string& outcome, const std::string& summary,
                   const std::string& json);

  RecorderStats stats() const;
  /// Waits at most `timeout` (wall time) until every accepted record is written. Never call it
  /// from the tick thread of a flight; for tools and tests.
  bool drain(std::chrono::milliseconds timeout) const;
  /// Detaches from the tree, writes what is queued plus a LoggerStatus, closes the bag, joins the
  /// thread. Idempotent; the destructor calls it. Topics stay advertised until destruction (so
  /// subscribers still get what roscpp has queued).
  void close();

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
  bt::Tree* tree_;
};

/// What `dronebee tree run --bag FILE` / `dronebee run --bag FILE` call: a recorder writing FILE.
std::unique_ptr<MissionRecorder> makeBagRecorder(bt::Tree& tree, const std::string& bag_path,
                                                 RecorderOptions options = {});

}  // namespace dronebee::ros
