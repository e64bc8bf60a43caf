#include "runtime/sim_mission.hpp"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <thread>

#include "actions/register_harvest_nodes.hpp"
#include "bt_core/factory.hpp"
#include "control/flight_controller.hpp"
#include "control/flight_controller_config.hpp"
#include "estimation/ekf_config.hpp"
#include "estimation/fruit_map_service.hpp"
#include "perception/color_apple_detector.hpp"
#include "perception/color_tracker.hpp"
#include "runtime/ekf_localization.hpp"
#include "runtime/perception_pipeline.hpp"
#include "runtime/sim_gripper.hpp"
#include "runtime/sim_safety.hpp"
#include "sim/simulator.hpp"

namespace dronebee::runtime {

namespace {

sim::SimulatorConfig simulatorConfig(const MissionConfig& c) {
  auto s = sim::SimulatorConfig::fromFiles(c.vehicle, c.world, c.sensors);
  s.vehicle.battery.initial_soc = c.battery_soc;
  s.sensors.stereo.enabled = c.stereo_images;
  s.enable_labels = false;  // ground truth boxes are for scoring detectors, not for flying
  if (c.apple_count >= 0) s.world.apples.count = c.apple_count;
  s.world.turbulence.mean_wind.x() += c.mean_wind_x;
  if (!c.turbulence) s.world.turbulence.enabled = false;
  return s;
}

perception::CameraMount cameraMount(const sim::SensorParams& sensors) {
  perception::CameraMount m;
  m.intrinsics = sensors.rgbd.color.intrinsics;
  m.position = sensors.rgbd.color.position;
  m.body_to_camera = sensors.rgbd.color.body_to_camera;
  return m;
}

const char* graspName(services::GraspKind k) {
  switch (k) {
    case services::GraspKind::kFull: return "full";
    case services::GraspKind::kPartial: return "partial";
    case services::GraspKind::kTrellis: return "trellis";
    case services::GraspKind::kNone: return "none";
  }
  return "none";
}

// Where the jaw really was against the nearest hanging apple, in the body frame (x forward): what
// a reader needs to see why a grasp closed on nothing.
std::string describeMiss(const sim::Simulator& simulator) {
  const auto truth = simulator.groundTruth();
  const Eigen::Vector3d jaw = simulator.gripper().jaw_center;
  double best = 1e9;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (const auto& a : simulator.apples()) {
    if (a.status != services::AppleStatus::kOnStem && a.status != services::AppleStatus::kGripped) continue;
    const double d = (a.center - jaw).norm();
    if (d < best) {
      best = d;
      offset = truth.pose.orientation.conjugate() * (a.center - jaw);
    }
  }
  char buf[128];
  std::snprintf(buf, sizeof buf, "nearest apple %.3f m from the jaw (x %+.3f, y %+.3f, z %+.3f)", best, offset.x(),
                offset.y(), offset.z());
  return buf;
}
// The leaves copy their services at registration, before a recorder (which needs the built tree)
// can exist: they log into this slot, which forwards to whoever is plugged in later.
class ServiceCallLoggerSlot final : public services::ServiceCallLogger {
 public:
  void logServiceCall(services::ServiceCallRecord r) override { target_->logServiceCall(std::move(r)); }
  bool enabled() const override { return target_->enabled(); }
  void plug(services::ServiceCallLogger* t) { target_ = t ? t : &services::nullServiceCallLogger(); }

 private:
  services::ServiceCallLogger* target_ = &services::nullServiceCallLogger();
};

}  // namespace

struct SimMission::Impl {
  explicit Impl(const MissionConfig& c)
      : clock(std::make_shared<bt::SimClock>()),
        simulator(simulatorConfig(c), c.seed, clock.get()),
        controller(control::loadFlightControllerConfig(c.controller), *clock),
        localization(estimation::loadEkfConfig(c.estimator), *clock),
        tracker(detector),
        pipeline(detector, tracker,
                 perception::DepthCentroid(cameraMount(simulator.config().sensors),
                                           [&] {
                                             perception::DepthCentroidParams p;
                                             p.depth_noise_coeff = simulator.config().sensors.rgbd.depth.coeff;
                                             return p;
                                           }()),
                 fruit_map,
                 [&] {
                   PerceptionPipelineParams p;
                   p.jaw_center_body = simulator.config().vehicle.jaw.jaw_center;
                   return p;
                 }()),
        gripper(simulator,
                [&] {
                  GripperJudgeParams p;
                  p.stroke_max = simulator.config().vehicle.jaw.stroke_max;
                  return p;
                }()),
        kill_switch(*clock, c.kill_switch_at_s < 0 ? -1 : bt::fromSeconds(c.kill_switch_at_s)),
        battery(simulator) {
    services.flight = &controller;
    services.localization = &localization;
    services.fruit_map = &fruit_map;
    services.perception = &pipeline;
    services.gripper = &gripper;
    services.kill_switch = &kill_switch;
    services.battery = &battery;
    services.logger = &logger_slot;
    services.geometry.jaw_center_body = simulator.config().vehicle.jaw.jaw_center;
    services.geometry.camera_body = simulator.config().sensors.rgbd.color.position;
  }

  std::shared_ptr<bt::SimClock> clock;
  sim::Simulator simulator;
  control::FlightController controller;
  EkfLocalization localization;
  estimation::FruitMapService fruit_map;
  perception::ColorAppleDetector detector;
  perception::ColorTracker tracker;
  PerceptionPipeline pipeline;
  SimGripper gripper;
  ScriptedKillSwitch kill_switch;
  SimBatteryMonitor battery;
  ServiceCallLoggerSlot logger_slot;
  services::MissionServices services;

  bt::BehaviorTreeFactory factory;
  bt::Tree tree;
  MissionEventLog events;
  bt::Nanoseconds control_period = 0;
  long steps_per_tick = 1;
  long step_count = 0;
  bt::NodeStatus status = bt::NodeStatus::IDLE;
  double energy_j = 0;
  std::string crash;
  services::LocalizationHealth last_health = services::LocalizationHealth::kUninitialized;
  std::vector<std::string> notes;
};


SimMission::SimMission(const MissionConfig& config, const RunOptions& options)
    : config_(config), options_(options), impl_(std::make_unique<Impl>(config)) {
  Impl& m = *impl_;
  m.control_period = bt::fromSeconds(1.0 / config.control_hz);
  m.steps_per_tick = std::max<long>(1, std::lround(config.control_hz / config.tick_hz));
  m.factory.setClock(m.clock);
  actions::registerHarvestNodes(m.factory, m.services);
  m.factory.registerBehaviorTreeFromFile(options.tree_override.empty() ? config.tree : options.tree_override);
  m.tree = m.factory.createTree(options.main_tree.empty() ? m.factory.mainTreeId() : options.main_tree);
  m.tree.addObserver(m.events);
}

SimMission::~SimMission() = default;

bt::Tree& SimMission::tree() { return impl_->tree; }
sim::Simulator& SimMission::simulator() { return impl_->simulator; }
const services::FruitMap& SimMission::fruitMap() const { return impl_->fruit_map; }
void SimMission::setServiceCallLogger(services::ServiceCallLogger* logger) { impl_->logger_slot.plug(logger); }

bt::NodeStatus SimMission::step() {
  Impl& m = *impl_;
  // Controller on the latest estimate first, so the tree sees a controller that knows the state;
  // a setpoint the tick changes takes effect at the next control step.
  const auto estimate = m.localization.estimate();
  if (estimate.health != m.last_health) {
    char note[160];
    const auto& st = m.localization.ekf().stats();
    std::snprintf(note, sizeof note, "%.2f s: localization %s (poses accepted %llu, rejected %llu, reinit %llu)",
                  bt::toSeconds(m.clock->now()), services::toString(estimate.health),
                  static_cast<unsigned long long>(st.poses_accepted), static_cast<unsigned long long>(st.poses_rejected),
                  static_cast<unsigned long long>(st.reinitializations));
    m.notes.push_back(note);
    m.last_health = estimate.health;
  }
  if (estimate.health != services::LocalizationHealth::kUninitialized)
    m.simulator.setCommand(m.controller.update(estimate.state));
  if (m.step_count % m.steps_per_tick == 0) m.status = m.tree.tickOnce();
  if (m.events.graspJustFinished()) {
    const auto g = m.simulator.gripper();
    m.events.setGraspTruth(graspName(g.grasp), g.apple_id, describeMiss(m.simulator));
  }
  ++m.step_count;
  m.simulator.setArmed(m.controller.phase() != services::FlightPhase::kDisarmed);

  m.simulator.step(m.control_period);

  for (const auto& s : m.simulator.takeImu()) m.localization.addImu(s);
  const double now_s = bt::toSeconds(m.clock->now());
  const bool outage = config_.pose_outage_at_s >= 0 && now_s >= config_.pose_outage_at_s &&
                      now_s < config_.pose_outage_at_s + config_.pose_outage_s;
  for (const auto& p : m.simulator.takePoses())
    if (!outage) m.localization.addPose(p);
  for (const auto& f : m.simulator.takeGripperFeedback()) m.gripper.onFeedback(f);
  auto frames = m.simulator.takeRgbd();
  if (m.pipeline.active() && m.localization.ekf().initialized()) {
    const auto state = m.localization.ekf().state();
    const Eigen::Matrix<double, 6, 6> cov = m.localization.ekf().covariance().block<6, 6>(0, 0);
    for (const auto& f : frames) m.pipeline.onFrame(f, state.pose, cov);
  }
  const auto b = m.simulator.battery();
  m.energy_j += b.voltage * b.current * bt::toSeconds(m.control_period);

  // A crash ends the run: upside down, or through the floor.
  const auto truth = m.simulator.groundTruth();
  const double tilt = std::acos(std::clamp((truth.pose.orientation * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
  if (tilt > 1.3) m.crash = "crash: tilted " + std::to_string(static_cast<int>(tilt * 57.3)) + " deg";
  if (truth.pose.position.z() < -0.2) m.crash = "crash: below the floor";
  return m.status;
}

MissionReport SimMission::run() {
  Impl& m = *impl_;
  const auto wall0 = std::chrono::steady_clock::now();
  const double limit = config_.time_limit_s;
  double next_progress = 0;
  double next_telemetry = 0;
  const double soc0 = m.simulator.battery().state_of_charge;
  std::string outcome;
  while (true) {
    const bt::NodeStatus s = step();
    const double t = bt::toSeconds(m.clock->now());
    if (options_.on_progress && t >= next_progress) {
      MissionProgress p;
      p.sim_time_s = t;
      p.active_leaf = m.events.activeLeaf();
      for (const auto& a : m.simulator.apples()) p.delivered += a.status == services::AppleStatus::kDelivered;
      p.battery_soc = m.simulator.battery().state_of_charge;
      p.position = m.simulator.groundTruth().pose.position;
      options_.on_progress(p);
      next_progress += options_.progress_period_s;
    }
    if (options_.on_telemetry && t >= next_telemetry) {
      MissionTelemetry tm;
      tm.sim_time_s = t;
      tm.position_truth = m.simulator.groundTruth().pose.position;
      tm.position_estimate = m.localization.estimate().state.pose.position;
      const auto b = m.simulator.battery();
      tm.battery_soc = b.state_of_charge;
      tm.battery_voltage = b.voltage;
      tm.thrust_percent = m.controller.lastCommand().thrust_percent;
      options_.on_telemetry(tm);
      next_telemetry += options_.telemetry_period_s;
    }
    if (options_.realtime)
      std::this_thread::sleep_until(wall0 + std::chrono::nanoseconds(m.clock->now()));
    if (s == bt::NodeStatus::SUCCESS || s == bt::NodeStatus::FAILURE) {
      outcome = std::string(bt::toString(s));
      break;
    }
    if (!m.crash.empty()) {
      outcome = m.crash;
      break;
    }
    if (t >= limit) {
      outcome = "time limit";
      break;
    }
  }
  m.tree.haltTree();

  MissionReport r;
  r.outcome = outcome;
  r.tree_status = std::string(bt::toString(m.status));
  r.sim_time_s = bt::toSeconds(m.clock->now());
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.ticks = m.tree.tickCount();
  r.energy_wh = m.energy_j / 3600.0;
  r.battery_start = soc0;
  r.battery_end = m.simulator.battery().state_of_charge;
  const double takeoff = m.events.takeOffStart();
  const double touchdown = m.events.touchDown();
  if (takeoff >= 0) r.flight_time_s = (touchdown >= 0 ? touchdown : r.sim_time_s) - takeoff;
  for (const auto& a : m.simulator.apples()) {
    ++r.apples_in_world;
    r.delivered += a.status == services::AppleStatus::kDelivered;
    r.dropped += a.status == services::AppleStatus::kDropped;
  }
  r.fruit_detected = static_cast<int>(m.fruit_map.instances().size());
  r.attempts = m.events.attempts();
  r.notes = m.notes;
  r.attempted = static_cast<int>(r.attempts.size());
  double total = 0;
  int delivered_attempts = 0;
  for (const auto& a : r.attempts) {
    r.grasped_full += a.grasp == "full";
    r.grasped_partial += a.grasp == "partial";
    r.grasped_trellis += a.grasp == "trellis";
    if (a.delivered) {
      total += a.end_s - a.start_s;
      ++delivered_attempts;
    }
  }
  r.time_per_fruit_s = delivered_attempts ? total / delivered_attempts : 0.0;
  return r;
}

}  // namespace dronebee::runtime
