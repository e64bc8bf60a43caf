#include "sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>

#include "description/description_files.hpp"
#include "sim/autopilot.hpp"
#include "sim/battery.hpp"
#include "sim/camera_sensors.hpp"
#include "sim/config_loader.hpp"
#include "sim/dryden.hpp"
#include "sim/gripper.hpp"
#include "sim/ground_contact.hpp"
#include "sim/imu_model.hpp"
#include "sim/mass_properties.hpp"
#include "sim/pose_sensor.hpp"
#include "sim/rigid_body.hpp"
#include "sim/rotors.hpp"
#include "sim/sensor_clock.hpp"
#include "sim/world.hpp"

namespace dronebee::sim {

SimulatorConfig SimulatorConfig::fromFiles(const std::string& vehicle_yaml, const std::string& world_yaml,
                                           const std::string& sensors_yaml) {
  SimulatorConfig c;
  c.vehicle = description::loadVehicleParams(vehicle_yaml);
  c.world = loadWorldParams(world_yaml);
  c.sensors = description::loadSensorParams(sensors_yaml);
  return c;
}

namespace {

constexpr double kDt = 1e-3;  // = kPhysicsStep in seconds
constexpr double kGravity = RigidBody::kGravity;

/// What the sensors need from one physics instant.
struct Snapshot {
  bt::Nanoseconds t = 0;
  BodyState state;
  BodyAcceleration acc;
  Eigen::Vector3d specific_force = Eigen::Vector3d(0, 0, kGravity);  // at the IMU, body
};

services::Pose interpolatePose(const Snapshot& a, const Snapshot& b, bt::Nanoseconds t) {
  const double u = b.t > a.t ? static_cast<double>(t - a.t) / static_cast<double>(b.t - a.t) : 1.0;
  services::Pose p;
  p.position = (1 - u) * a.state.position + u * b.state.position;
  p.orientation = a.state.orientation.slerp(u, b.state.orientation);
  return p;
}

}  // namespace

struct Simulator::Impl {
  Impl(SimulatorConfig cfg, std::uint64_t seed_in, bt::SimClock* external)
      : config(std::move(cfg)),
        seed(seed_in),
        clock(external ? external : &own_clock),
        start(clock->now()),
        physics_time(start),
        world(config.world, seed),
        rotors(config.vehicle.rotors),
        battery(config.vehicle.battery),
        empty_mass(combine({config.vehicle.airframe, config.vehicle.gripper})),
        autopilot(config.vehicle.autopilot, rotors, empty_mass.inertia_origin),
        gripper(config.vehicle.jaw, config.world.apples.detach_force, seed),
        turbulence(config.world.turbulence, seed),
        imu(config.sensors.imu, rotors.count(), seed),
        pose_sensor(config.sensors.pose, seed),
        wash_rng(seed, "rotor_wash"),
        rotor_phase(rotors.count(), 0.0),
        wash_noise(world.apples().size(), Eigen::Vector3d::Zero()),
        imu_clock(start, config.sensors.imu.rate_hz),
        pose_clock(start, config.sensors.pose.rate_hz),
        gripper_clock(start, config.vehicle.jaw.feedback_rate_hz),
        stereo_clock(start, config.sensors.stereo.rate_hz),
        rgbd_clock(start, config.sensors.rgbd.rate_hz) {
    if (start % kPhysicsStep != 0) {
      throw std::invalid_argument("Simulator: the clock must start on a whole millisecond");
    }
    for (const ForcePulse& p : config.world.pulses) pulses.add(p);
    Rng phase_rng(seed, "rotor_phase");
    for (double& ph : rotor_phase) ph = phase_rng.uniform(0.0, 2.0 * M_PI);
    body.setMassProperties(empty_mass);
    BodyState& s = body.state();
    s.orientation = Eigen::AngleAxisd(config.world.takeoff_yaw, Eigen::Vector3d::UnitZ());
    if (config.start_height < 0) {
      double lowest = 0.0;
      for (const Eigen::Vector3d& f : config.vehicle.ground.feet) lowest = std::min(lowest, f.z());
      // Start resting on the gear at its static compression.
      const double sink =
          empty_mass.mass * kGravity / (config.vehicle.ground.stiffness * config.vehicle.ground.feet.size());
      s.position = config.world.takeoff + Eigen::Vector3d(0, 0, -lowest - sink);
      armed = false;
    } else {
      s.position = config.world.takeoff + Eigen::Vector3d(0, 0, config.start_height);
      armed = true;
      const double hover = rotors.speedForThrust(empty_mass.mass * kGravity / rotors.count());
      rotors.setSpeeds(std::vector<double>(rotors.count(), hover));
      battery.update(0.0, rotors.shaftPower());
      services::AttitudeCommand cmd;
      cmd.yaw = config.world.takeoff_yaw;
      cmd.thrust_percent = hoverPercent();
      autopilot.setCommand(cmd);
    }
    cur = snapshotNow();
    prev = cur;
    stereo_on = config.enable_cameras && config.sensors.stereo.enabled;
    rgbd_on = config.enable_cameras && config.sensors.rgbd.enabled;
    if (stereo_on || rgbd_on) cameras = std::make_unique<CameraSensors>(config.sensors, world, seed);
    history.push_back(cur);
  }

  /// Body pose at time t from the recent physics history (clamped to what is kept).
  services::Pose poseAt(bt::Nanoseconds t) const {
    if (t <= history.front().t) return interpolatePose(history.front(), history.front(), t);
    for (std::size_t i = history.size() - 1; i > 0; --i) {
      if (history[i - 1].t <= t) return interpolatePose(history[i - 1], history[i], t);
    }
    return interpolatePose(history.back(), history.back(), t);
  }

  /// Accelerations (and so ground truth / the next IMU interpolation) with the current mass.
  void refreshSnapshot() {
    cur = snapshotNow();
    if (!history.empty()) history.back() = cur;
  }

  // ---- physics -------------------------------------------------------------------------------
  Wrench wrenchAt(const BodyState& s, const Eigen::Vector3d& f_ext_world) const {
    Wrench w = rotors.wrench(s, wind);
    const Eigen::Vector3d v_air = s.orientation.conjugate() * (s.velocity - wind);
    const description::AeroParams& aero = config.vehicle.aero;
    const Eigen::Vector3d drag =
        -0.5 * aero.air_density * aero.drag_area.cwiseProduct(v_air.cwiseAbs()).cwiseProduct(v_air);
    w.force += drag;  // at the origin (simplification: no aerodynamic moment)
    const Wrench g = groundWrench(config.vehicle.ground, s);
    const Wrench c = gripper.contactWrench(s, world);
    const Eigen::Vector3d f_ext = s.orientation.conjugate() * f_ext_world;
    w.force += g.force + c.force + f_ext;
    w.torque += g.torque + c.torque + body.massProperties().com.cross(f_ext);
    return w;
  }

  void updateMass() {
    std::vector<description::RigidPart> parts{config.vehicle.airframe, config.vehicle.gripper};
    if (gripper.appleId() >= 0) {
      const Apple& a = world.apples()[static_cast<std::size_t>(gripper.appleId())];
      parts.push_back(solidSphere(a.mass, a.radius, gripper.appleOffset()));
    }
    if (payload) parts.push_back(*payload);
    body.setMassProperties(combine(parts));
  }

  double hoverPercent() const {
    const double weight = body.massProperties().mass * kGravity;
    const description::RotorParams& rp = config.vehicle.rotors;
    const double n = static_cast<double>(rotors.count());
    const double w_hover = rotors.speedForThrust(weight / n);
    const double shaft = n * rp.torque_coeff * w_hover * w_hover * w_hover;
    const double volts = battery.terminalVoltageAt(shaft);
    const double duty = w_hover / (rp.max_speed * volts / rp.reference_voltage);
    return 100.0 * duty * duty;
  }

  void stepWash() {
    const WorldParams& wp = config.world;
    const double weight = body.massProperties().mass * kGravity;
    double thrust = 0;
    for (std::size_t i = 0; i < rotors.count(); ++i) thrust += rotors.thrust(i);
    const double ratio = std::sqrt(std::max(0.0, thrust / weight));
    std::vector<Eigen::Vector3d> forces(world.apples().size(), Eigen::Vector3d::Zero());
    const Eigen::Vector3d p = body.state().position;
    const double decay = std::exp(-kDt / 0.3);
    for (std::size_t i = 0; i < world.apples().size(); ++i) {
      const Apple& a = world.apples()[i];
      // Low-pass (0.3 s) random fluctuation of the wash at each apple.
      wash_noise[i] = decay * wash_noise[i] + std::sqrt(1 - decay * decay) * wash_rng.gaussian3();
      Eigen::Vector3d d = a.center - p;
      d.z() = 0;
      const double dist = d.norm();
      if (dist >= wp.wash.radius || dist < 1e-6) continue;
      const double v = wp.wash.induced_velocity * ratio * (1 - dist / wp.wash.radius) * (1 - dist / wp.wash.radius);
      const double f = 0.5 * config.vehicle.aero.air_density * wp.wash.drag_coeff * M_PI * a.radius * a.radius * v * v;
      forces[i] = f * (d / dist + wp.wash.fluctuation * wash_noise[i]);
    }
    world.stepSway(kDt, forces);
  }

  // Stick apples are where their scripted motion puts them (unless the jaw holds one).
  void moveSticks() {
    for (const StickHold& h : sticks) {
      if (gripper.appleId() == h.id) continue;
      Apple& a = world.apples()[static_cast<std::size_t>(h.id)];
      a.center = a.rest_center + h.motion.offset(physics_time);
      a.velocity = h.motion.velocity(physics_time);
    }
  }

  Snapshot snapshotNow() const {
    Snapshot snap;
    snap.t = physics_time;
    snap.state = body.state();
    snap.acc = body.accelerations(snap.state, wrenchAt(snap.state, pulses.force(physics_time)));
    const Eigen::Vector3d& r = config.vehicle.imu_position;
    const Eigen::Vector3d& w = snap.state.angular_velocity;
    const Eigen::Vector3d a_imu_body = snap.state.orientation.conjugate() * snap.acc.linear_world +
                                       snap.acc.angular_body.cross(r) + w.cross(w.cross(r));
    snap.specific_force = a_imu_body + snap.state.orientation.conjugate() * Eigen::Vector3d(0, 0, kGravity);
    return snap;
  }

  void physicsStep() {
    const bt::Nanoseconds t0 = physics_time;
    BodyState& s = body.state();
    const std::vector<double>& duty = autopilot.update(kDt, s.orientation, s.angular_velocity);
    rotors.update(kDt, duty, battery.terminalVoltage(), armed);
    battery.update(kDt, rotors.shaftPower());
    const TurbulenceParams& tp = config.world.turbulence;
    const double airspeed = std::max(tp.mean_wind.norm(), s.velocity.norm());
    const Eigen::Vector3d gust = turbulence.step(kDt, airspeed);
    const double near =
        1.0 + (tp.near_trellis_gain - 1.0) * std::exp(-world.distanceToTrellis(s.position) / tp.near_trellis_decay);
    wind = tp.enabled ? (tp.mean_wind + near * gust).eval() : Eigen::Vector3d::Zero().eval();
    gripper.update(kDt, s, world);
    if (gripper.payloadChanged()) updateMass();
    const Eigen::Vector3d f_ext = pulses.force(t0);
    body.step(kDt, [&](const BodyState& st) { return wrenchAt(st, f_ext); });
    for (std::size_t i = 0; i < rotors.count(); ++i) {
      rotor_phase[i] = std::fmod(rotor_phase[i] + rotors.speeds()[i] * kDt, 2.0 * M_PI);
    }
    stepWash();
    physics_time = t0 + kPhysicsStep;
    moveSticks();
    prev = cur;
    cur = snapshotNow();
    history.push_back(cur);
    if (history.size() > 256) history.pop_front();
    if (gripper.appleId() >= 0) {  // keep the held apple's ground truth on the jaw
      Apple& a = world.apples()[static_cast<std::size_t>(gripper.appleId())];
      a.center = cur.state.position + cur.state.orientation * gripper.appleOffset();
    }
    emitSensors();
  }

  void emitSensors() {
    if (config.enable_imu) {
      while (imu_clock.next() <= cur.t) {
        const bt::Nanoseconds ts = imu_clock.next();
        const double u = static_cast<double>(ts - prev.t) / static_cast<double>(cur.t - prev.t);
        const Eigen::Vector3d f = (1 - u) * prev.specific_force + u * cur.specific_force;
        const Eigen::Vector3d w = (1 - u) * prev.state.angular_velocity + u * cur.state.angular_velocity;
        std::vector<double> phase(rotors.count()), ratio(rotors.count());
        for (std::size_t i = 0; i < rotors.count(); ++i) {
          phase[i] = rotor_phase[i] - rotors.speeds()[i] * bt::toSeconds(cur.t - ts);
          ratio[i] = rotors.speeds()[i] / config.vehicle.rotors.max_speed;
        }
        imu_queue.push_back(imu.sample(ts, f, w, phase, ratio));
        imu_clock.advance();
      }
    }
    if (config.enable_pose_sensor) {
      while (pose_clock.next() <= cur.t) {
        pose_sensor.capture(pose_clock.next(), interpolatePose(prev, cur, pose_clock.next()));
        pose_clock.advance();
      }
    }
    // The own arm and jaw, with the jaw's opening now (only when a frame is due).
    auto refreshParts = [&] {
      if (config.sensors.stereo.draw_vehicle || config.sensors.rgbd.draw_vehicle) {
        cameras->setVehicleParts(vehicleParts(config.vehicle.jaw, gripper.jawRadius()));
      }
    };
    if (stereo_on) {
      // A pair is complete once the later camera has captured (skew may be either sign).
      const bt::Nanoseconds skew = bt::fromSeconds(config.sensors.stereo.skew);
      while (stereo_clock.next() + std::max<bt::Nanoseconds>(skew, 0) <= cur.t) {
        const bt::Nanoseconds t0 = stereo_clock.next();
        refreshParts();
        services::StereoFrame f;
        f.left = cameras->renderGrey(0, poseAt(t0), t0);
        f.right = cameras->renderGrey(1, poseAt(t0 + skew), t0 + skew);
        stereo_queue.push_back(std::move(f));
        stereo_clock.advance();
      }
    }
    if (rgbd_on) {
      while (rgbd_clock.next() <= cur.t) {
        const bt::Nanoseconds t = rgbd_clock.next();
        refreshParts();
        rgbd_queue.push_back(cameras->renderRgbd(poseAt(t), t, config.enable_labels));
        rgbd_clock.advance();
      }
    }
    if (config.enable_gripper_feedback) {
      while (gripper_clock.next() <= cur.t) {
        gripper_queue.push_back(gripper.feedback(gripper_clock.next()));
        gripper_clock.advance();
      }
    }
  }

  SimulatorConfig config;
  std::uint64_t seed;
  bt::SimClock own_clock;
  bt::SimClock* clock;
  bt::Nanoseconds start;
  bt::Nanoseconds physics_time;
  World world;
  RigidBody body;
  Rotors rotors;
  Battery battery;
  MassProperties empty_mass;
  Autopilot autopilot;
  Gripper gripper;
  DrydenTurbulence turbulence;
  PulseSchedule pulses;
  ImuModel imu;
  SlamLikePoseSensor pose_sensor;
  Rng wash_rng;
  std::vector<double> rotor_phase;
  std::vector<Eigen::Vector3d> wash_noise;
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();
  bool armed = false;
  Snapshot prev, cur;
  SensorClock imu_clock, pose_clock, gripper_clock, stereo_clock, rgbd_clock;
  bool stereo_on = false, rgbd_on = false;
  std::unique_ptr<CameraSensors> cameras;
  std::optional<description::RigidPart> payload;  // attachPayload()
  struct StickHold {
    int id;
    StickMotion motion;
  };
  std::vector<StickHold> sticks;  // addAppleOnStick(), setStickMotion()
  std::deque<Snapshot> history;
  std::vector<services::ImuSample> imu_queue;
  std::vector<services::PoseStamped> pose_queue;
  std::vector<services::StereoFrame> stereo_queue;
  std::vector<LabelledRgbdFrame> rgbd_queue;
  std::vector<services::GripperFeedback> gripper_queue;
};

Simulator::Simulator(SimulatorConfig config, std::uint64_t seed, bt::SimClock* clock)
    : impl_(std::make_unique<Impl>(std::move(config), seed, clock)) {}

Simulator::~Simulator() = default;

void Simulator::setCommand(const services::AttitudeCommand& command) {
  impl_->autopilot.setCommand(command);
}

void Simulator::setArmed(bool armed) {
  if (armed && !impl_->armed) impl_->autopilot.reset();
  impl_->armed = armed;
}

void Simulator::setGripperTarget(double stroke) {
  impl_->gripper.setTarget(stroke);
}
void Simulator::openGripper() {
  impl_->gripper.setTarget(0.0);
}
void Simulator::closeGripper() {
  impl_->gripper.setTarget(impl_->config.vehicle.jaw.stroke_max);
}
void Simulator::addForcePulse(const ForcePulse& pulse) {
  impl_->pulses.add(pulse);
}

void Simulator::attachPayload(double mass, const Eigen::Vector3d& body_position, double radius) {
  if (!(mass > 0) || !(radius >= 0) || !body_position.allFinite()) {
    throw std::invalid_argument("Simulator::attachPayload: mass must be > 0, radius >= 0, position finite");
  }
  impl_->payload = solidSphere(mass, radius, body_position);
  impl_->payload->name = "payload";
  impl_->updateMass();
  impl_->refreshSnapshot();
}

void Simulator::detachPayload() {
  if (!impl_->payload) return;
  impl_->payload.reset();
  impl_->updateMass();
  impl_->refreshSnapshot();
}

bool Simulator::hasPayload() const {
  return impl_->payload.has_value();
}

int Simulator::addAppleOnStick(const StickApple& spec) {
  if (!spec.center.allFinite() || !(spec.radius > 0) || !(spec.mass > 0) || !(spec.stick_length >= 0)) {
    throw std::invalid_argument("Simulator::addAppleOnStick: centre finite, radius and mass > 0, stick length >= 0");
  }
  Apple a;
  a.center = spec.center;
  a.radius = spec.radius;
  a.mass = spec.mass;
  a.color = spec.color;
  a.stick_length = spec.stick_length;
  const int id = impl_->world.addAppleOnStick(a);
  impl_->wash_noise.emplace_back(Eigen::Vector3d::Zero());
  impl_->sticks.push_back({id, StickMotion{}});
  return id;
}

void Simulator::setStickMotion(int id, const StickMotion& motion) {
  for (auto& h : impl_->sticks) {
    if (h.id != id) continue;
    h.motion = motion;
    return;
  }
  throw std::invalid_argument("Simulator::setStickMotion: apple " + std::to_string(id) + " is not on a stick");
}

void Simulator::setVehicleState(const services::VehicleState& state) {
  BodyState& s = impl_->body.state();
  s.position = state.pose.position;
  s.orientation = state.pose.orientation.normalized();
  s.velocity = state.velocity;
  s.angular_velocity = state.angular_velocity;
  impl_->cur = impl_->snapshotNow();
  impl_->prev = impl_->cur;
  impl_->history.clear();
  impl_->history.push_back(impl_->cur);
}

void Simulator::step(bt::Nanoseconds dt) {
  if (dt < 0) throw std::invalid_argument("Simulator::step: negative dt");
  impl_->clock->advance(dt);
  const bt::Nanoseconds now = impl_->clock->now();
  while (impl_->physics_time + kPhysicsStep <= now) impl_->physicsStep();
  for (auto& p : impl_->pose_sensor.deliver(now)) impl_->pose_queue.push_back(p);
}

bt::Nanoseconds Simulator::now() const {
  return impl_->clock->now();
}
const bt::Clock& Simulator::clock() const {
  return *impl_->clock;
}

namespace {
template <typename T>
std::vector<T> drain(std::vector<T>& queue) {
  std::vector<T> out;
  out.swap(queue);
  return out;
}
}  // namespace

std::vector<services::ImuSample> Simulator::takeImu() {
  return drain(impl_->imu_queue);
}
std::vector<services::PoseStamped> Simulator::takePoses() {
  return drain(impl_->pose_queue);
}
std::vector<services::StereoFrame> Simulator::takeStereo() {
  return drain(impl_->stereo_queue);
}
std::vector<LabelledRgbdFrame> Simulator::takeRgbd() {
  return drain(impl_->rgbd_queue);
}
std::vector<services::GripperFeedback> Simulator::takeGripperFeedback() {
  return drain(impl_->gripper_queue);
}

services::BatteryState Simulator::battery() const {
  return impl_->battery.state(impl_->physics_time);
}

services::VehicleState Simulator::groundTruth() const {
  const Snapshot& c = impl_->cur;
  services::VehicleState v;
  v.stamp = c.t;
  v.pose.position = c.state.position;
  v.pose.orientation = c.state.orientation;
  v.velocity = c.state.velocity;
  v.angular_velocity = c.state.angular_velocity;
  v.acceleration = c.acc.linear_world;
  return v;
}

std::vector<services::AppleTruth> Simulator::apples() const {
  std::vector<services::AppleTruth> out;
  for (const Apple& a : impl_->world.apples()) {
    services::AppleTruth t;
    t.id = a.id;
    t.center = a.center;
    t.radius = a.radius;
    t.mass = a.mass;
    t.status = a.status;
    t.visibility = a.visibility;
    out.push_back(t);
  }
  return out;
}

GripperTruth Simulator::gripper() const {
  const Gripper& g = impl_->gripper;
  GripperTruth t;
  t.stroke = g.stroke();
  t.target = g.target();
  t.jaw_radius = g.jawRadius();
  const BodyState& s = impl_->body.state();
  t.jaw_center = s.position + s.orientation * impl_->config.vehicle.jaw.jaw_center;
  t.grasp = g.grasp();
  t.apple_id = g.appleId();
  return t;
}

MassTruth Simulator::massProperties() const {
  const MassProperties& mp = impl_->body.massProperties();
  return MassTruth{mp.mass, mp.com, mp.inertia_origin};
}

std::vector<double> Simulator::rotorThrusts() const {
  std::vector<double> out;
  for (std::size_t i = 0; i < impl_->rotors.count(); ++i) out.push_back(impl_->rotors.thrust(i));
  return out;
}

double Simulator::totalThrust() const {
  double t = 0;
  for (double f : rotorThrusts()) t += f;
  return t;
}

double Simulator::hoverThrustPercent() const {
  return impl_->hoverPercent();
}
Eigen::Vector3d Simulator::imuAccelBias() const {
  return impl_->imu.accelBias();
}
Eigen::Vector3d Simulator::imuGyroBias() const {
  return impl_->imu.gyroBias();
}
Eigen::Vector3d Simulator::windAtVehicle() const {
  return impl_->wind;
}
const SimulatorConfig& Simulator::config() const {
  return impl_->config;
}

}  // namespace dronebee::sim
