#include "runtime/mission_core.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "bt_core/factory.hpp"
#include "control/flight_controller.hpp"
#include "control/flight_controller_config.hpp"
#include "control/gripper_judge.hpp"
#include "estimation/ekf_config.hpp"
#include "estimation/ekf_localization.hpp"
#include "estimation/fruit_map_service.hpp"
#include "perception/color_apple_detector.hpp"
#include "perception/color_tracker.hpp"
#include "perception/detector_factory.hpp"
#include "perception/perception_pipeline.hpp"
#include "planning/rig_search_planner.hpp"
#include "runtime/harvest_leaves.hpp"

// Nothing here may include sim/: the core runs on the drone's (or the ROS node's) inputs as well.
namespace dronebee::runtime {

namespace {

/// The search's model of what the colour camera sees, from the same description as perception's:
/// the arm tube from the central frame to the jaw, and the jaw as wide as its open fingertip circle.
planning::ViewModelParams viewModel(const OnboardGeometry& g) {
  planning::ViewModelParams p;
  p.intrinsics = g.color_intrinsics;
  p.camera_body = g.camera_position_body;
  p.body_to_camera = g.body_to_camera;
  p.arm_root = Eigen::Vector3d(0.10, g.jaw_center_body.y(), g.jaw_center_body.z());
  p.arm_tip = g.jaw_center_body;
  p.jaw_radius = g.jaw_open_radius + 0.01;  // fingertips and their spokes
  return p;
}

perception::CameraMount cameraMount(const OnboardGeometry& g) {
  perception::CameraMount m;
  m.intrinsics = g.color_intrinsics;
  m.position = g.camera_position_body;
  m.body_to_camera = g.body_to_camera;
  return m;
}

/// services::Gripper whose commands go out through ControlOutput; its state is judged from the
/// stroke feedback alone (as on the drone: the P16-P's potentiometer voltage).
class CommandedGripper final : public services::Gripper {
 public:
  CommandedGripper(const bt::Clock& clock, control::GripperJudgeParams p) : clock_(clock), params_(p), judge_(p) {}
  void open() override { setStroke(0.0); }
  void close() override { setStroke(params_.stroke_max); }
  void setStroke(double stroke) override {
    const double s = std::clamp(stroke, 0.0, params_.stroke_max);
    judge_.onCommand(s, clock_.now());
    pending_ = s;
  }
  services::GripperStatus status() const override { return judge_.status(); }
  void onFeedback(const services::GripperFeedback& f) { judge_.onFeedback(f); }
  /// The last target set since the previous call (only the last one matters to the actuator).
  std::optional<double> takePending() {
    auto p = pending_;
    pending_.reset();
    return p;
  }

 private:
  const bt::Clock& clock_;
  control::GripperJudgeParams params_;
  control::GripperJudge judge_;
  std::optional<double> pending_;
};

/// Passes the detector's output through and keeps a copy while someone records it (the ROS
/// node's detections topic, a bag): the pipeline sees exactly what the detector returned.
class DetectionTap final : public services::FruitDetector {
 public:
  explicit DetectionTap(services::FruitDetector& d) : detector_(d) {}
  std::vector<services::FruitDetection> detect(const services::Image& rgb) override {
    auto r = detector_.detect(rgb);
    if (keep_) taken_.push_back(DetectionSet{rgb.stamp, r});
    return r;
  }
  std::string name() const override { return detector_.name(); }
  void keep(bool on) { keep_ = on; }
  std::vector<DetectionSet> take() { return std::exchange(taken_, {}); }

 private:
  services::FruitDetector& detector_;
  bool keep_ = false;
  std::vector<DetectionSet> taken_;
};

/// The ground station's switch (latched) or the scenario's scripted press, whichever comes first.
class KillSwitchInput final : public services::KillSwitch {
 public:
  KillSwitchInput(const bt::Clock& clock, bt::Nanoseconds press_at) : clock_(clock), press_at_(press_at) {}
  bool pressed() const override { return latched_ || (press_at_ >= 0 && clock_.now() >= press_at_); }
  void set(bool pressed) { latched_ = latched_ || pressed; }

 private:
  const bt::Clock& clock_;
  bt::Nanoseconds press_at_;
  bool latched_ = false;
};

/// The latest battery telemetry the caller handed in.
class BatteryInput final : public services::BatteryMonitor {
 public:
  services::BatteryState battery() const override { return state_; }
  void set(const services::BatteryState& b) { state_ = b; }

 private:
  services::BatteryState state_;
};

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

estimation::FruitMapParams fruitMapParams(const MissionConfig& c) {
  estimation::FruitMapParams p;
  if (c.fruit_map_random_walk >= 0) p.random_walk = c.fruit_map_random_walk;
  return p;
}

}  // namespace

struct MissionCore::Impl {
  Impl(const MissionConfig& c, const OnboardGeometry& g, std::shared_ptr<const bt::Clock> clk)
      : clock(std::move(clk)),
        controller(control::loadFlightControllerConfig(c.controller), *clock),
        localization(estimation::loadEkfConfig(c.estimator), *clock),
        fruit_map(fruitMapParams(c)),
        detector(perception::makeFruitDetector([&] {
          perception::DetectorChoice d;
          d.name = c.detector;
          d.model = c.detector_model;
          return d;
        }())),
        tracker(color_candidates),
        tap(*detector),
        pipeline(tap, tracker,
                 perception::DepthCentroid(cameraMount(g),
                                           [&] {
                                             perception::DepthCentroidParams p;
                                             p.depth_noise_coeff = g.depth_noise_coeff;
                                             return p;
                                           }()),
                 fruit_map,
                 [&] {
                   perception::PerceptionPipelineParams p;
                   p.jaw_center_body = g.jaw_center_body;
                   return p;
                 }()),
        gripper(*clock,
                [&] {
                  control::GripperJudgeParams p;
                  p.stroke_max = g.stroke_max;
                  return p;
                }()),
        kill_switch(*clock, c.kill_switch_at_s < 0 ? -1 : bt::fromSeconds(c.kill_switch_at_s)),
        search(planning::ViewModel(viewModel(g))) {
    services.flight = &controller;
    services.localization = &localization;
    services.fruit_map = &fruit_map;
    services.perception = &pipeline;
    services.gripper = &gripper;
    services.kill_switch = &kill_switch;
    services.battery = &battery;
    services.search = &search;
    services.logger = &logger_slot;
    services.geometry.jaw_center_body = g.jaw_center_body;
    services.geometry.camera_body = g.camera_position_body;
    services.geometry.jaw_open_radius = g.jaw_open_radius;
    services.geometry.jaw_closed_radius = g.jaw_closed_radius;
    services.geometry.jaw_stroke_max = g.stroke_max;
  }

  std::shared_ptr<const bt::Clock> clock;
  control::FlightController controller;
  estimation::EkfLocalization localization;
  estimation::FruitMapService fruit_map;
  std::unique_ptr<services::FruitDetector> detector;  // the mission config's (colour or FFD)
  // Servoing follows one apple frame by frame; its candidates come from the colour detector
  // whichever detector finds the apples: it costs about a tenth of FFD per frame (bench_ffd), and
  // the tracker judges candidates by their colour anyway.
  perception::ColorAppleDetector color_candidates;
  perception::ColorTracker tracker;
  DetectionTap tap;
  perception::PerceptionPipeline pipeline;
  CommandedGripper gripper;
  KillSwitchInput kill_switch;
  BatteryInput battery;
  planning::RigSearchPlanner search;
  ServiceCallLoggerSlot logger_slot;
  services::MissionServices services;

  bt::BehaviorTreeFactory factory;
  bt::Tree tree;
  MissionEventLog events;
  bt::Nanoseconds control_period = 0;
  long steps_per_tick = 1;
  long step_count = 0;
  bt::NodeStatus status = bt::NodeStatus::IDLE;
  bool battery_seen = false;
  double battery_first = 0;
  services::EnergyMeter energy;  // from the telemetry handed in
  services::LocalizationHealth last_health = services::LocalizationHealth::kUninitialized;
  std::vector<std::string> notes;
};

MissionCore::MissionCore(const MissionConfig& config, const OnboardGeometry& geometry,
                         std::shared_ptr<const bt::Clock> clock, const std::string& tree_override,
                         const std::string& main_tree)
    : impl_(std::make_unique<Impl>(config, geometry, std::move(clock))) {
  Impl& m = *impl_;
  m.control_period = bt::fromSeconds(1.0 / config.control_hz);
  m.steps_per_tick = std::max<long>(1, std::lround(config.control_hz / config.tick_hz));
  m.factory.setClock(m.clock);
  runtime::registerHarvestNodes(m.factory, m.services);
  m.factory.registerBehaviorTreeFromFile(tree_override.empty() ? config.tree : tree_override);
  m.tree = m.factory.createTree(main_tree.empty() ? m.factory.mainTreeId() : main_tree);
  m.tree.addObserver(m.events);
}

MissionCore::~MissionCore() = default;

void MissionCore::setBattery(const services::BatteryState& b) {
  Impl& m = *impl_;
  if (!m.battery_seen) m.battery_first = b.state_of_charge;
  m.battery_seen = true;
  m.battery.set(b);
}
void MissionCore::setKillSwitch(bool pressed) {
  impl_->kill_switch.set(pressed);
}
void MissionCore::addImu(const services::ImuSample& s) {
  impl_->localization.addImu(s);
}
void MissionCore::addPose(const services::PoseStamped& p) {
  impl_->localization.addPose(p);
}
void MissionCore::addGripperFeedback(const services::GripperFeedback& f) {
  impl_->gripper.onFeedback(f);
}
bool MissionCore::wantsFrames() const {
  return impl_->pipeline.active() && impl_->localization.ekf().initialized();
}
void MissionCore::addRgbd(const std::vector<services::RgbdFrame>& frames) {
  Impl& m = *impl_;
  // Decided once for the period's frames: a frame that ends the track does not drop the next.
  if (frames.empty() || !wantsFrames()) return;
  // The pose at processing time stands in for the pose at capture time: frames arrive within the
  // control period they were captured in.
  const auto state = m.localization.ekf().state();
  const Eigen::Matrix<double, 6, 6> cov = m.localization.ekf().covariance().block<6, 6>(0, 0);
  for (const auto& f : frames) m.pipeline.onFrame(f, state.pose, cov);
}

ControlOutput MissionCore::control() {
  Impl& m = *impl_;
  ControlOutput out;
  const auto b = m.battery.battery();
  m.energy.add(b, bt::toSeconds(m.control_period));
  // Controller on the latest estimate first, so the tree sees a controller that knows the state;
  // a setpoint the tick changes takes effect at the next control step.
  const auto estimate = m.localization.estimate();
  if (estimate.health != m.last_health) {
    char note[160];
    const auto& st = m.localization.ekf().stats();
    std::snprintf(note, sizeof note, "%.2f s: localization %s (poses accepted %llu, rejected %llu, reinit %llu)",
                  bt::toSeconds(m.clock->now()), services::toString(estimate.health),
                  static_cast<unsigned long long>(st.poses_accepted),
                  static_cast<unsigned long long>(st.poses_rejected),
                  static_cast<unsigned long long>(st.reinitializations));
    m.notes.emplace_back(note);
    m.last_health = estimate.health;
  }
  if (estimate.health != services::LocalizationHealth::kUninitialized) {
    out.command = m.controller.update(estimate.state);
    out.command_valid = true;
  }
  if (m.step_count % m.steps_per_tick == 0) {
    m.status = m.tree.tickOnce();
    out.ticked = true;
  }
  ++m.step_count;
  out.gripper_target = m.gripper.takePending();
  out.armed = m.controller.phase() != services::FlightPhase::kDisarmed;
  out.status = m.status;
  return out;
}

void MissionCore::halt() {
  impl_->tree.haltTree();
}
bt::Tree& MissionCore::tree() {
  return impl_->tree;
}
bt::NodeStatus MissionCore::status() const {
  return impl_->status;
}
MissionEventLog& MissionCore::events() {
  return impl_->events;
}
const services::FruitMap& MissionCore::fruitMap() const {
  return impl_->fruit_map;
}
services::LocalizationEstimate MissionCore::estimate() const {
  return impl_->localization.estimate();
}
const services::AttitudeCommand& MissionCore::lastCommand() const {
  return impl_->controller.lastCommand();
}
services::FlightPhase MissionCore::phase() const {
  return impl_->controller.phase();
}
const std::vector<std::string>& MissionCore::notes() const {
  return impl_->notes;
}
void MissionCore::setServiceCallLogger(services::ServiceCallLogger* logger) {
  impl_->logger_slot.plug(logger);
}
void MissionCore::recordDetections(bool on) {
  impl_->tap.keep(on);
}
std::vector<DetectionSet> MissionCore::takeDetections() {
  return impl_->tap.take();
}
std::string MissionCore::detectorName() const {
  return impl_->tap.name();
}
bt::Nanoseconds MissionCore::controlPeriod() const {
  return impl_->control_period;
}

OnboardReport MissionCore::onboardReport(const std::string& outcome) const {
  const Impl& m = *impl_;
  OnboardReport r;
  r.outcome = outcome;
  r.tree_status = std::string(bt::toString(m.status));
  r.sim_time_s = bt::toSeconds(m.clock->now());
  r.ticks = m.tree.tickCount();
  r.energy_wh = m.energy.wattHours();
  r.battery_start = m.battery_first;
  r.battery_end = m.battery.battery().state_of_charge;
  const double takeoff = m.events.takeOffStart();
  const double touchdown = m.events.touchDown();
  if (takeoff >= 0) r.flight_time_s = (touchdown >= 0 ? touchdown : r.sim_time_s) - takeoff;
  for (const auto& f : m.fruit_map.instances()) {
    r.fruit_positions.push_back(f.position);
    r.fruit_left += f.state != services::FruitState::kDelivered;
  }
  r.attempts = m.events.attempts();
  r.search = m.search.status();
  r.search_flight_s = m.events.searchFlight();
  r.notes = m.notes;
  return r;
}

}  // namespace dronebee::runtime
