#include "experiments/control/control_experiments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "control/lee_attitude.hpp"
#include "services/so3.hpp"
#include "sim/gripper.hpp"
#include "sim/world.hpp"

namespace dronebee::experiments {
namespace {

using control::ThrustLawKind;
using services::AxisSetpoint;
using services::FlightPhase;

constexpr double kHoverAltitude = 1.0;  // m
constexpr double kGravity = 9.81;
constexpr double kMaxTiltDeg = 35.0;   // the autopilot's limit (configs/vehicle, DJI)
constexpr double kFullTiltDeg = 30.0;  // "asks for nearly all of it"

// ---- set-up ------------------------------------------------------------------------------

struct Setup {
  const ExperimentOptions& options;
  double hover_percent_full = 0.0;  // measured once at full battery, see calibrate()

  LoopConfig config(ThrustLawKind law, double soc) const {
    LoopConfig c;
    c.sim = sim::SimulatorConfig::fromFiles(options.vehicle_yaml, options.world_yaml, options.sensors_yaml);
    c.sim.enable_cameras = false;  // control experiments need IMU + pose sensor only
    c.sim.enable_labels = false;
    c.sim.vehicle.battery.initial_soc = soc;
    c.controller = control::loadFlightControllerConfig(options.controller_yaml);
    c.controller.thrust_law = law;
    // Both laws get the same one-time hover calibration at full battery: TMAF only as its
    // starting value, DA-style as its thrust model (N per %). At 50 % battery that model is
    // wrong, which is the case the paper makes.
    c.controller.hover_thrust_percent = hover_percent_full;
    c.controller.da_style.newtons_per_percent = c.controller.da_style.mass_estimate * kGravity / hover_percent_full;
    c.ekf = estimation::loadEkfConfig(options.ekf_yaml);
    c.seed = options.seed;
    return c;
  }
};

double calibrateHoverPercent(const ExperimentOptions& options) {
  sim::SimulatorConfig c =
      sim::SimulatorConfig::fromFiles(options.vehicle_yaml, options.world_yaml, options.sensors_yaml);
  c.enable_cameras = false;
  c.start_height = kHoverAltitude;
  c.vehicle.battery.initial_soc = 1.0;
  const sim::Simulator s(c, options.seed);
  return s.hoverThrustPercent();
}

/// Arm, take off to 1 m, hold the take-off point for `settle` s. Returns a reason on failure.
std::string takeOffAndSettle(ClosedLoop& loop, double settle) {
  if (!loop.runUntil([&] { return loop.ekf().initialized(); }, 2.0)) return "EKF never started";
  loop.run(0.5);
  if (auto r = loop.controller().arm(); !r) return "arm refused: " + r.reason;
  if (auto r = loop.controller().takeOff(kHoverAltitude); !r) return "take-off refused: " + r.reason;
  const bool done = loop.runUntil([&] { return loop.controller().phase() == FlightPhase::kFlying; }, 20.0);
  // The world origin is the take-off point: hover right above it (also when the take-off never
  // settled inside its tolerance; the scored figures then show how far off it stays).
  loop.controller().goTo(Eigen::Vector3d(0.0, 0.0, kHoverAltitude), 0.0);
  loop.run(settle);
  return done ? std::string() : "take-off did not settle within tolerance in 20 s (scored anyway)";
}

std::vector<LoopSample> since(const ClosedLoop& loop, std::size_t first) {
  return {loop.samples().begin() + static_cast<long>(first), loop.samples().end()};
}

double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / v.size());
}

void addSaturation(CaseResult& r) {
  double thrust = 0, tilt = 0, mean_thrust = 0;
  for (const LoopSample& s : r.trace) {
    thrust += s.thrust_saturated;
    tilt += s.tilt_saturated;
    mean_thrust += s.thrust_percent / r.trace.size();
  }
  r.metrics.push_back({"thrust_saturated_steps", thrust, ""});
  r.metrics.push_back({"tilt_saturated_steps", tilt, ""});
  r.metrics.push_back({"mean_thrust", mean_thrust, "%"});
}

// ---- experiments -------------------------------------------------------------------------

CaseResult hover(const Setup& setup, ThrustLawKind law, double soc, double seconds) {
  CaseResult r{"hover", control::toString(law), "battery " + std::to_string(int(soc * 100)) + " %", {}, {}, {}};
  ClosedLoop loop(setup.config(law, soc));
  r.note = takeOffAndSettle(loop, 5.0);
  const std::size_t first = loop.samples().size();
  loop.run(seconds);
  r.trace = since(loop, first);
  std::vector<double> e, ez, exy, eekf;
  double worst = 0;
  for (const LoopSample& s : r.trace) {
    const Eigen::Vector3d d = s.position - s.setpoint;
    e.push_back(d.norm());
    ez.push_back(d.z());
    exy.push_back(d.head<2>().norm());
    eekf.push_back((s.estimate - s.position).norm());
    worst = std::max(worst, d.norm());
  }
  r.metrics = {{"rmse", rms(e), "m"},
               {"rmse_z", rms(ez), "m"},
               {"rmse_xy", rms(exy), "m"},
               {"max_error", worst, "m"},
               {"ekf_rmse", rms(eekf), "m"}};
  addSaturation(r);
  return r;
}

std::string pulseCondition(double duration) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "6 x 15 N half-sine %g s", duration);
  return buf;
}

/// Six 15 N (peak) half-sine pulses of `duration` s, every 15 s, horizontal at 0, 90, 180, 270,
/// 45, 225 deg. The paper's push is "sudden"; see kDefaultPulseDuration for the shape we score.
CaseResult pulses(const Setup& setup, ThrustLawKind law, double seconds, double duration) {
  CaseResult r{"pulses", control::toString(law), pulseCondition(duration), {}, {}, {}};
  ClosedLoop loop(setup.config(law, 1.0));
  r.note = takeOffAndSettle(loop, 5.0);
  const double t0 = loop.time();
  const double angles_deg[6] = {0, 90, 180, 270, 45, 225};
  std::vector<double> onsets;
  for (int k = 0; k < 6; ++k) {
    sim::ForcePulse p;
    p.start = bt::fromSeconds(t0 + 15.0 * (k + 1));
    p.duration = duration;
    p.magnitude = 15.0;
    const double a = services::degToRad(angles_deg[k]);
    p.direction = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    p.shape = sim::PulseShape::kHalfSine;
    loop.sim().addForcePulse(p);
    onsets.push_back(15.0 * (k + 1));
  }
  const std::size_t first = loop.samples().size();
  loop.run(seconds);
  r.trace = since(loop, first);
  for (LoopSample& s : r.trace) s.t -= t0;

  // Recovery is judged on |p - p_sp| smoothed by a trailing 0.5 s mean, so that single noisy
  // samples of the quiet hover (its max is ~1.7 x its RMSE) do not count as "not recovered".
  std::vector<double> err, smooth;
  for (const LoopSample& s : r.trace) err.push_back((s.position - s.setpoint).norm());
  const std::size_t window = 50;  // control periods = 0.5 s
  double run_sum = 0;
  for (std::size_t i = 0; i < err.size(); ++i) {
    run_sum += err[i];
    if (i >= window) run_sum -= err[i - window];
    smooth.push_back(run_sum / static_cast<double>(std::min(i + 1, window)));
  }
  std::vector<double> quiet;
  double quiet_mean = 0;
  for (std::size_t i = 0; i < r.trace.size(); ++i) {
    if (r.trace[i].t < onsets.front()) quiet.push_back(err[i]), quiet_mean += err[i];
  }
  if (!quiet.empty()) quiet_mean /= static_cast<double>(quiet.size());
  const double baseline = rms(quiet);
  const double band = std::max(0.01, 2.0 * quiet_mean);
  double peak_sum = 0, peak_max = 0, rec_sum = 0, rec_max = 0, moved_sum = 0, moved_max = 0;
  double full_tilt_sum = 0, back_sum = 0, back_max = 0;
  int recovered = 0, n_full_tilt = 0, back = 0;
  for (double onset : onsets) {
    // Where the vehicle stood in the second before the push: the pose sensor's modelled drift
    // (random walk 2 mm/sqrt(s), configs/sensors/default.yaml) has it 1-3 cm off the setpoint by
    // the later pulses, an offset the controller cannot see. "Moved" is the push's own doing.
    Eigen::Vector3d before = Eigen::Vector3d::Zero();
    int n_before = 0;
    for (const LoopSample& s : r.trace) {
      if (s.t >= onset - 1.0 && s.t < onset) before += s.position, ++n_before;
    }
    if (n_before > 0) before /= n_before;
    double peak = 0, moved = 0, last_out = onset, full_tilt_at = NAN, moved_at = onset;
    double returned_at = NAN;
    std::vector<double> away;  // |p - p_before| over the window, for its trailing 0.5 s mean
    double away_sum = 0;
    for (std::size_t i = 0; i < r.trace.size(); ++i) {
      const double t = r.trace[i].t;
      if (t < onset || t >= onset + 15.0) continue;
      away.push_back((r.trace[i].position - before).norm());
      away_sum += away.back();
      if (away.size() > window) away_sum -= away[away.size() - 1 - window];
      const double away_smooth = away_sum / static_cast<double>(std::min(away.size(), window));
      const LoopSample& s = r.trace[i];
      const double cmd_tilt = std::acos(std::cos(s.roll_command) * std::cos(s.pitch_command));
      if (std::isnan(full_tilt_at) && cmd_tilt >= services::degToRad(kFullTiltDeg)) full_tilt_at = t;
      peak = std::max(peak, err[i]);
      if (t < onset + 3.0 && away.back() > moved) moved = away.back(), moved_at = t, returned_at = NAN;
      if (t > moved_at && std::isnan(returned_at) && away_smooth <= band) returned_at = t;
      if (smooth[i] > band) last_out = t;
    }
    peak_sum += peak / onsets.size();
    peak_max = std::max(peak_max, peak);
    moved_sum += moved / onsets.size();
    moved_max = std::max(moved_max, moved);
    if (!std::isnan(full_tilt_at)) full_tilt_sum += full_tilt_at - onset, ++n_full_tilt;
    // Recovered: back inside the band for good (the rest of the 15 s window, at least 1 s).
    if (last_out < onset + 14.0) {
      ++recovered;
      rec_sum += last_out - onset;
      rec_max = std::max(rec_max, last_out - onset);
    }
    // Back where it stood: the first time after the peak displacement that the displacement from
    // p_before, 0.5 s smoothed, is inside the band again. Against p_before, not the setpoint, so
    // the pose sensor's drift (1-3 cm over the run, a few mm within a window) does not count;
    // the first return, not "for good", so that later hover noise does not either.
    if (!std::isnan(returned_at)) {
      ++back;
      back_sum += returned_at - onset;
      back_max = std::max(back_max, returned_at - onset);
    }
  }
  r.metrics = {{"impulse", 15.0 * duration * 2.0 / services::kPi, "N s"},
               {"baseline_rmse", baseline, "m"},
               {"peak_offset_mean", peak_sum, "m"},
               {"peak_offset_max", peak_max, "m"},
               {"peak_moved_mean", moved_sum, "m"},
               {"peak_moved_max", moved_max, "m"},
               // How soon the controller asks the autopilot for (nearly) all the tilt it has:
               // from then on only the autopilot's attitude response limits the push-back.
               {"full_tilt_command_delay_mean", n_full_tilt ? full_tilt_sum / n_full_tilt : NAN, "s"},
               {"pulses_full_tilt_commanded", double(n_full_tilt), "of 6"},
               {"recovery_band", band, "m"},
               {"recovery_time_mean", recovered ? rec_sum / recovered : NAN, "s"},
               {"recovery_time_max", recovered ? rec_max : NAN, "s"},
               {"pulses_recovered", double(recovered), "of 6"},
               {"return_time_mean", back ? back_sum / back : NAN, "s"},
               {"return_time_max", back ? back_max : NAN, "s"},
               {"pulses_returned", double(back), "of 6"}};
  addSaturation(r);
  return r;
}

/// How long the grasp case backs off before it gives up on the stem letting go. At 0.15 m/s the
/// stem (200 N/m) reaches its 8 N detach force after ~4 cm of stretch; what takes the time is the
/// thrust law building the 8 N backward force (seeds 1-5: TMAF 1.0-1.6 s, DA-style 2.0-2.3 s).
/// 10 s (was 5 s) is far beyond either law on every seed, so a case that still fails says
/// something is wrong: seed 3 failed because the fingers held a batten, not for want of time.
constexpr double kBackOffLimit = 10.0;
/// How far (m) the jaw may miss the apple's centre along each axis and still close on the apple
/// before any batten: the grasp pose's settle tolerance (2 cm on the EKF's estimate) plus the
/// estimate's own ~1 cm error. (Seed 3's apple nearest the middle, 3 cm in radius, is clear of
/// wood with the jaw centred, but the jaw stood 1.8 cm further in and its fingers reached the
/// batten behind the apple.)
constexpr double kGraspMargin = 0.03;

/// The largest contact radius trellis wood would offer the closing fingers with the jaw (axis +x,
/// yaw 0) at `jaw`, as sim/gripper.cpp computes it (rho + half thickness, for battens crossing
/// the fingers' axial span); 0 if none.
double battenContactRadius(const sim::World& world, const Eigen::Vector3d& jaw, double finger_length) {
  const double half = 0.5 * finger_length;
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double worst = 0.0;
  for (const sim::Batten& b : world.battens()) {
    const Eigen::Vector3d q = sim::closestOnSecondSegment(jaw - half * axis, jaw + half * axis, b.a, b.b);
    const double along = (q - jaw).dot(axis);
    if (std::abs(along) > half + b.half_thickness) continue;
    worst = std::max(worst, ((q - jaw) - along * axis).norm() + b.half_thickness);
  }
  return worst;
}

/// Whether the fingers close on `apple` before any wood wherever the jaw stands within
/// kGraspMargin of its centre (corners and faces of that cube). The gripper takes the object
/// with the largest contact radius; the apple offers at least its radius.
bool graspClearOfTrellis(const sim::World& world, const sim::Apple& apple, double finger_length) {
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        const Eigen::Vector3d jaw = apple.rest_center + kGraspMargin * Eigen::Vector3d(i, j, k);
        if (battenContactRadius(world, jaw, finger_length) >= apple.radius) return false;
      }
    }
  }
  return true;
}

/// The apple the grasp case picks: nearest the middle of the harvesting region among those the
/// jaw can close on clear of the trellis. The layout is drawn per seed and some apples hang in
/// front of a batten (seed 3's apple nearest the middle does: the fingers closed on the trellis
/// and the case measured nothing), so the choice is made on the world's geometry before flying,
/// the same for both laws. Returns the index in World::apples(), -1 if none qualifies.
int pickGraspApple(const sim::World& world, double finger_length) {
  int best = -1;
  double best_score = 0.0;
  for (std::size_t i = 0; i < world.apples().size(); ++i) {
    const sim::Apple& a = world.apples()[i];
    if (!graspClearOfTrellis(world, a, finger_length)) continue;
    const double score = std::abs(a.rest_center.y()) + std::abs(a.rest_center.z() - 1.15);
    if (best < 0 || score < best_score) best = static_cast<int>(i), best_score = score;
  }
  return best;
}

/// Flies the jaw around the chosen apple (pickGraspApple), closes the gripper, then backs off at
/// 0.15 m/s (x velocity mode, y and z held) until the stem lets go. The simulator's
/// attachPayload() gives the bare attach case ("attach" experiment); here the issue's "300 g
/// apple attaches at the gripper tip" happens the physical way: the gripped apple is rigid with
/// the vehicle, its stem carries its weight and pulls back like a spring (200 N/m) until the stem
/// force passes the world's detach force (8 N in configs/worlds/nominal.yaml). At that instant
/// the apple's weight (~3 N, 0.84 m ahead of the rotor centroid) and the release of the stem's
/// pull (~7.5 N backward, which the controller had built up to pull) hit the vehicle together, a
/// harsher step than a bare attach.
CaseResult grasp(const Setup& setup, ThrustLawKind law) {
  CaseResult r{"grasp", control::toString(law), "apple gripped and pulled off its stem", {}, {}, {}};
  ClosedLoop loop(setup.config(law, 1.0));
  r.note = takeOffAndSettle(loop, 3.0);
  const sim::SimulatorConfig& sc = loop.sim().config();
  const sim::World world(sc.world, setup.options.seed);  // the simulator's world, same seed
  const int index = pickGraspApple(world, sc.vehicle.jaw.finger_length);
  const std::vector<services::AppleTruth> apples = loop.sim().apples();
  if (index < 0 || static_cast<std::size_t>(index) >= apples.size()) {
    r.note = "world has no apple the jaw can reach clear of the trellis";
    return r;
  }
  const services::AppleTruth& apple = apples[static_cast<std::size_t>(index)];
  const Eigen::Vector3d jaw = sc.vehicle.jaw.jaw_center;
  const Eigen::Vector3d at = apple.center - jaw;  // yaw 0: body axes are world axes
  auto& fc = loop.controller();
  const services::SetpointTolerance tol{0.02, 0.05, 0.05, 1.0};
  fc.goTo(at - Eigen::Vector3d(0.35, 0, 0), 0.0);
  loop.runUntil([&] { return fc.setpointReached(tol); }, 20.0);
  fc.goTo(at, 0.0);
  if (!loop.runUntil([&] { return fc.setpointReached(tol); }, 20.0)) {
    r.note += " did not settle at the grasp pose;";
  }
  const std::size_t first = loop.samples().size();
  const double t0 = loop.time();
  loop.sim().closeGripper();
  loop.runUntil([&] { return loop.sim().gripper().grasp != services::GraspKind::kNone; }, 5.0);
  const services::GraspKind kind = loop.sim().gripper().grasp;
  loop.run(1.0);
  services::FlightSetpoint back = fc.setpoint();
  back.x = AxisSetpoint::moveAt(-0.15);
  fc.setSetpoint(back);
  const auto harvested = [&] {
    for (const auto& a : loop.sim().apples()) {
      if (a.id == apple.id) return a.status == services::AppleStatus::kHarvested;
    }
    return false;
  };
  const double t_back = loop.time() - t0;
  const bool detached = loop.runUntil(harvested, kBackOffLimit);
  const double t_detach = loop.time() - t0;
  loop.run(1.0);
  fc.holdPosition();
  loop.run(5.0);
  r.trace = since(loop, first);
  for (LoopSample& s : r.trace) s.t -= t0;

  double pitch0 = 0;
  for (std::size_t i = 0; i < std::min<std::size_t>(50, r.trace.size()); ++i) {
    pitch0 += r.trace[i].rpy.y() / std::min<std::size_t>(50, r.trace.size());
  }
  double peak_pitch = 0, peak_yz = 0, peak_z = 0, peak_hold = 0, throw_vx = 0;
  for (const LoopSample& s : r.trace) {
    peak_pitch = std::max(peak_pitch, std::abs(s.rpy.y() - pitch0));
    const Eigen::Vector3d d = s.position - s.setpoint;
    peak_yz = std::max(peak_yz, d.tail<2>().norm());
    peak_z = std::max(peak_z, std::abs(d.z()));
    // The throw: how far x's velocity leaves the commanded back-off in the second after detach.
    if (detached && s.t >= t_detach && s.t < t_detach + 1.0) {
      throw_vx = std::max(throw_vx, std::abs(s.velocity.x() - back.x.velocity));
    }
    if (s.t > t_detach + 1.0) peak_hold = std::max(peak_hold, d.norm());
  }
  r.metrics = {{"apple_mass", apple.mass, "kg"},
               {"grasp_full", kind == services::GraspKind::kFull ? 1.0 : 0.0, "bool"},
               {"detached", detached ? 1.0 : 0.0, "bool"},
               {"apple_index", double(index), ""},
               {"detach_time", t_detach, "s"},
               {"back_off_time", t_detach - t_back, "s"},
               {"peak_pitch", services::radToDeg(peak_pitch), "deg"},
               {"peak_excursion_yz", peak_yz, "m"},
               {"peak_excursion_z", peak_z, "m"},
               {"peak_excursion_hold", peak_hold, "m"},
               {"detach_vx_error", throw_vx, "m/s"},
               {"stem_detach_force", loop.sim().config().world.apples.detach_force, "N"}};
  if (kind == services::GraspKind::kNone) r.note += " gripper closed on nothing;";
  if (kind == services::GraspKind::kTrellis) r.note += " gripper closed on the trellis;";
  if (!detached) r.note += " apple did not come off its stem in 10 s of backing off;";
  addSaturation(r);
  return r;
}

/// The grasp transient as written: hovering at 1 m, a 300 g apple (a 4 cm sphere)
/// attaches rigidly at the jaw, 0.84 m ahead (Simulator::attachPayload, the composite mass, CoM
/// and inertia change in one step; neither the controller nor the autopilot is told). No stem,
/// no trellis: the bare step in payload, the same on every seed but for the noise.
CaseResult attach(const Setup& setup, ThrustLawKind law) {
  CaseResult r{"attach", control::toString(law), "300 g attached at the jaw, hovering", {}, {}, {}};
  ClosedLoop loop(setup.config(law, 1.0));
  r.note = takeOffAndSettle(loop, 3.0);
  const Eigen::Vector3d jaw = loop.sim().config().vehicle.jaw.jaw_center;
  const double before = 3.0, window = 10.0;
  const std::size_t first = loop.samples().size();
  const double t0 = loop.time();
  loop.run(before);
  loop.sim().attachPayload(0.3, jaw, 0.04);
  loop.run(window);
  r.trace = since(loop, first);
  for (LoopSample& s : r.trace) s.t -= t0 + before;  // t = 0 at the attach

  // The pitch and position it held before: the hover's noise and the pose sensor's drift are
  // not the attach's doing.
  double pitch0 = 0, sq0 = 0;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  int n0 = 0;
  for (const LoopSample& s : r.trace) {
    if (s.t >= 0.0) continue;
    pitch0 += s.rpy.y();
    p0 += s.position;
    sq0 += (s.position - s.setpoint).squaredNorm();
    ++n0;
  }
  if (n0 > 0) pitch0 /= n0, p0 /= n0;
  double peak_pitch = 0, peak = 0, moved = 0, peak_z = 0, late_sq = 0;
  int n_late = 0;
  for (const LoopSample& s : r.trace) {
    if (s.t < 0.0) continue;
    const Eigen::Vector3d d = s.position - s.setpoint;
    peak_pitch = std::max(peak_pitch, std::abs(s.rpy.y() - pitch0));
    peak = std::max(peak, d.norm());
    if (s.t < 3.0) moved = std::max(moved, (s.position - p0).norm());
    peak_z = std::max(peak_z, std::abs(d.z()));
    if (s.t > 5.0) late_sq += d.squaredNorm(), ++n_late;
  }
  r.metrics = {{"payload_mass", 0.3, "kg"},
               {"peak_pitch", services::radToDeg(peak_pitch), "deg"},
               {"peak_excursion", peak, "m"},
               {"peak_moved", moved, "m"},
               {"peak_excursion_z", peak_z, "m"},
               {"rmse_before", n0 ? std::sqrt(sq0 / n0) : NAN, "m"},
               {"rmse_after_5s", n_late ? std::sqrt(late_sq / n_late) : NAN, "m"}};
  addSaturation(r);
  return r;
}

/// From hover, x at 0.25 m/s toward a point 1.2 m ahead while y and z hold; x switches to
/// position mode (bumplessly) where that mode's own reference speed equals 0.25 m/s, so it stops
/// 0.20 m short of the point.
CaseResult servo(const Setup& setup, ThrustLawKind law) {
  CaseResult r{"servo", control::toString(law), "vx 0.25 m/s, stop 0.20 m short", {}, {}, {}};
  LoopConfig config = setup.config(law, 1.0);
  const double kp = config.controller.horizontal.kp;
  ClosedLoop loop(config);
  r.note = takeOffAndSettle(loop, 3.0);
  auto& fc = loop.controller();
  const Eigen::Vector3d start = fc.setpoint().x.position * Eigen::Vector3d::UnitX() +
                                fc.setpoint().y.position * Eigen::Vector3d::UnitY() +
                                fc.setpoint().z.position * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d target = start + Eigen::Vector3d(1.2, 0, 0);
  const double speed = 0.25, standoff = 0.20;
  const double stop_x = target.x() - standoff;
  services::FlightSetpoint sp = fc.setpoint();
  sp.x = AxisSetpoint::moveAt(speed);
  const std::size_t first = loop.samples().size();
  const double t0 = loop.time();
  fc.setSetpoint(sp);
  loop.runUntil([&] { return loop.ekf().state().pose.position.x() >= stop_x - speed / kp; }, 20.0);
  const double t_switch = loop.time() - t0;
  sp.x = AxisSetpoint::holdAt(stop_x);
  fc.setSetpoint(sp);
  loop.run(6.0);
  r.trace = since(loop, first);
  for (LoopSample& s : r.trace) s.t -= t0;

  std::vector<double> v_err;
  double dev_y = 0, dev_z = 0, overshoot = 0, final_gap = 0, jump = 0;
  int n_final = 0;
  for (std::size_t i = 0; i < r.trace.size(); ++i) {
    const LoopSample& s = r.trace[i];
    dev_y = std::max(dev_y, std::abs(s.position.y() - start.y()));
    dev_z = std::max(dev_z, std::abs(s.position.z() - start.z()));
    if (s.t > 2.0 && s.t < t_switch) v_err.push_back(s.velocity.x() - speed);
    if (s.t > t_switch) overshoot = std::max(overshoot, s.position.x() - stop_x);
    if (s.t > r.trace.back().t - 1.0) final_gap += target.x() - s.position.x(), ++n_final;
    if (i > 0 && std::abs(s.t - t_switch) < 0.05) {
      jump = std::max(jump, std::abs(s.accel_desired.x() - r.trace[i - 1].accel_desired.x()));
    }
  }
  r.metrics = {{"stop_gap", n_final ? final_gap / n_final : NAN, "m"},
               {"stop_gap_error", n_final ? final_gap / n_final - standoff : NAN, "m"},
               {"overshoot", overshoot, "m"},
               {"vx_rmse", rms(v_err), "m/s"},
               {"max_dev_y", dev_y, "m"},
               {"max_dev_z", dev_z, "m"},
               {"switch_accel_step", jump, "m/s^2"}};
  addSaturation(r);
  return r;
}

/// The least push the emulated autopilot allows: no estimator, no controller, an oracle that
/// knows the push. `delay` s after the onset of one 15 N half-sine (the scored 0.25 s) it commands
/// the full 35 deg tilt straight against the push, with the thrust that keeps the altitude, and
/// holds it until the vehicle has stopped along the push (after the push's peak); the peak
/// displacement is then what
/// the autopilot's attitude response (~0.2 s to tilt) leaves for any controller with that
/// reaction time. Turbulence off, so the figure is the push's alone. Along x (pitch only) and at
/// 45 deg (roll and pitch).
CaseResult bound(const Setup& setup, double delay, double direction_deg) {
  char condition[96];
  std::snprintf(condition, sizeof condition, "15 N half-sine %g s at %g deg, reacts after %g s", kScoredPulseDuration,
                direction_deg, delay);
  CaseResult r{"bound", "oracle", condition, {}, {}, {}};
  sim::SimulatorConfig c =
      sim::SimulatorConfig::fromFiles(setup.options.vehicle_yaml, setup.options.world_yaml, setup.options.sensors_yaml);
  c.enable_cameras = false;
  c.enable_labels = false;
  c.start_height = kHoverAltitude;
  c.world.turbulence.enabled = false;
  sim::Simulator sim(c, setup.options.seed);
  const double hover = sim.hoverThrustPercent();
  const double onset = 1.0, period = 0.005, tilt = services::degToRad(kMaxTiltDeg);
  const double a = services::degToRad(direction_deg);
  const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
  sim::ForcePulse p;
  p.start = bt::fromSeconds(onset);
  p.duration = kScoredPulseDuration;
  p.magnitude = 15.0;
  p.direction = d;
  p.shape = sim::PulseShape::kHalfSine;
  sim.addForcePulse(p);
  const Eigen::Vector3d start = sim.groundTruth().pose.position;
  bool pushing_back = false, stopped = false;
  double peak = 0.0, stop_time = NAN;
  for (double t = 0.0; t < onset + 3.0; t += period) {
    const services::VehicleState g = sim.groundTruth();
    if (!stopped && !pushing_back && t >= onset + delay) pushing_back = true;
    // Stopped: moving no further along the push once it has passed its peak (before that, a
    // vehicle tilted early may still be drifting back against a push that is only building).
    if (pushing_back && t > onset + 0.5 * kScoredPulseDuration && g.velocity.dot(d) <= 0.0) {
      pushing_back = false;
      stopped = true;
      stop_time = t - onset;
    }
    services::AttitudeCommand cmd;
    if (pushing_back) {
      const Eigen::Vector3d force = -std::tan(tilt) * d + Eigen::Vector3d::UnitZ();
      const double up = (g.pose.orientation * Eigen::Vector3d::UnitZ()).z();
      cmd = control::toAttitudeCommand(control::desiredRotation(force, 0.0).rotation, hover / std::max(0.5, up),
                                       sim.now());
    } else {
      cmd = control::toAttitudeCommand(Eigen::Matrix3d::Identity(), hover, sim.now());
    }
    sim.setCommand(cmd);
    sim.step(bt::fromSeconds(period));
    if (t >= onset) peak = std::max(peak, (sim.groundTruth().pose.position - start).norm());
    if (stopped) break;
  }
  r.metrics = {{"reaction_delay", delay, "s"}, {"peak_moved", peak, "m"}, {"stop_time", stop_time, "s"}};
  return r;
}

bool wants(const ExperimentOptions& o, const std::string& name) {
  return std::find(o.experiments.begin(), o.experiments.end(), name) != o.experiments.end();
}

}  // namespace

double CaseResult::metric(const std::string& name) const {
  for (const Metric& m : metrics) {
    if (m.name == name) return m.value;
  }
  return NAN;
}

std::vector<CaseResult> runControlExperiments(const ExperimentOptions& options) {
  Setup setup{options, calibrateHoverPercent(options)};
  std::vector<CaseResult> out;
  for (ThrustLawKind law : {ThrustLawKind::kTmaf, ThrustLawKind::kDaStyle}) {
    if (wants(options, "hover")) {
      out.push_back(hover(setup, law, 1.0, options.hover_seconds));
      out.push_back(hover(setup, law, 0.5, options.hover_seconds));
    }
    if (wants(options, "pulses")) {
      for (double d : options.pulse_durations) out.push_back(pulses(setup, law, options.pulse_seconds, d));
    }
    if (wants(options, "grasp")) out.push_back(grasp(setup, law));
    if (wants(options, "attach")) out.push_back(attach(setup, law));
    if (wants(options, "servo")) out.push_back(servo(setup, law));
  }
  if (wants(options, "bound")) {
    for (double direction : {0.0, 45.0}) {
      for (double delay : {0.0, 0.02, 0.05, 0.08}) out.push_back(bound(setup, delay, direction));
    }
  }
  return out;
}

}  // namespace dronebee::experiments
