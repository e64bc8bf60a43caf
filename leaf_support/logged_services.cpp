#include "leaf_support/logged_services.hpp"

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace dronebee::leaf_support {

namespace {
struct ServiceName {
  ServiceSet bit;
  const char* field;
  const char* what;
};
constexpr ServiceName kServiceNames[] = {
    {kNeedFlight, "flight", "flight control"},
    {kNeedLocalization, "localization", "localization"},
    {kNeedFruitMap, "fruit_map", "fruit instance map"},
    {kNeedPerception, "perception", "fruit perception"},
    {kNeedGripper, "gripper", "gripper"},
    {kNeedKillSwitch, "kill_switch", "kill switch"},
    {kNeedBattery, "battery", "battery monitor"},
    {kNeedSearch, "search", "rig search"},
};

std::string commandText(const services::FlightCommandResult& r) {
  return r.accepted ? std::string("accepted") : "refused: " + r.reason;
}
const char* phaseText(services::FlightPhase p) {
  switch (p) {
    case services::FlightPhase::kDisarmed:
      return "disarmed";
    case services::FlightPhase::kIdle:
      return "idle";
    case services::FlightPhase::kTakingOff:
      return "taking_off";
    case services::FlightPhase::kFlying:
      return "flying";
    case services::FlightPhase::kLanding:
      return "landing";
  }
  return "?";
}
std::string axisText(const services::AxisSetpoint& a) {
  return a.mode == services::AxisMode::kPosition ? "pos " + formatNumber(a.position)
                                                 : "vel " + formatNumber(a.velocity);
}
}  // namespace

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string formatVector(const Eigen::Vector3d& v) {
  return formatNumber(v.x()) + ";" + formatNumber(v.y()) + ";" + formatNumber(v.z());
}

std::vector<std::string> serviceNames(ServiceSet needs) {
  std::vector<std::string> out;
  for (const auto& n : kServiceNames)
    if (needs & n.bit) out.emplace_back(n.field);
  return out;
}

ServiceSet missingServices(const services::MissionServices& s, ServiceSet needs) {
  ServiceSet missing = 0;
  if ((needs & kNeedFlight) && !s.flight) missing |= kNeedFlight;
  if ((needs & kNeedLocalization) && !s.localization) missing |= kNeedLocalization;
  if ((needs & kNeedFruitMap) && !s.fruit_map) missing |= kNeedFruitMap;
  if ((needs & kNeedPerception) && !s.perception) missing |= kNeedPerception;
  if ((needs & kNeedGripper) && !s.gripper) missing |= kNeedGripper;
  if ((needs & kNeedKillSwitch) && !s.kill_switch) missing |= kNeedKillSwitch;
  if ((needs & kNeedBattery) && !s.battery) missing |= kNeedBattery;
  if ((needs & kNeedSearch) && !s.search) missing |= kNeedSearch;
  return missing;
}

LoggedServices::LoggedServices(const services::MissionServices& services, const bt::TreeNode& caller, ServiceSet needs)
    : s_(services), caller_(caller) {
  if (!s_.logger) s_.logger = &services::nullServiceCallLogger();
  const ServiceSet missing = missingServices(services, needs);
  if (!missing) return;
  std::string list;
  for (const auto& n : kServiceNames) {
    if (!(missing & n.bit)) continue;
    if (!list.empty()) list += ", ";
    list += std::string(n.what) + " (MissionServices::" + n.field + ")";
  }
  throw std::runtime_error("leaf " + caller.registrationId() + " needs " + list +
                           ", which this configuration does not provide");
}

template <class Describe>
void LoggedServices::log(const char* service, bool ok, Describe&& describe) const {
  if (!s_.logger->enabled()) return;
  services::ServiceCallRecord r;
  r.service = service;
  r.caller = caller_.path();
  std::pair<std::string, std::string> text = describe();
  r.request = std::move(text.first);
  r.response = std::move(text.second);
  r.ok = ok;
  r.stamp = caller_.now();
  s_.logger->logServiceCall(std::move(r));
}

// ---- flight control -------------------------------------------------------------------------

template <class Request>
services::FlightCommandResult LoggedServices::logged(const char* service, Request&& request,
                                                     services::FlightCommandResult r) const {
  log(service, r.accepted, [&] { return std::pair{std::string(request()), commandText(r)}; });
  return r;
}

namespace {
constexpr auto kNoRequest = [] { return ""; };
}  // namespace

services::FlightCommandResult LoggedServices::arm() {
  return logged("flight_control/arm", kNoRequest, s_.flight->arm());
}
services::FlightCommandResult LoggedServices::disarm() {
  return logged("flight_control/disarm", kNoRequest, s_.flight->disarm());
}
services::FlightCommandResult LoggedServices::takeOff(double altitude) {
  return logged(
      "flight_control/take_off", [&] { return "altitude " + formatNumber(altitude); }, s_.flight->takeOff(altitude));
}
services::FlightCommandResult LoggedServices::holdPosition() {
  return logged("flight_control/hold_position", kNoRequest, s_.flight->holdPosition());
}
services::FlightCommandResult LoggedServices::goTo(const Eigen::Vector3d& position, double yaw) {
  return logged(
      "flight_control/go_to", [&] { return "position " + formatVector(position) + " yaw " + formatNumber(yaw); },
      s_.flight->goTo(position, yaw));
}
services::FlightCommandResult LoggedServices::setSetpoint(const services::FlightSetpoint& sp) {
  return logged(
      "flight_control/setpoint",
      [&] {
        return "x " + axisText(sp.x) + ", y " + axisText(sp.y) + ", z " + axisText(sp.z) + ", yaw " + axisText(sp.yaw);
      },
      s_.flight->setSetpoint(sp));
}
services::FlightCommandResult LoggedServices::land() {
  return logged("flight_control/land", kNoRequest, s_.flight->land());
}

services::FlightPhase LoggedServices::phase() const {
  const services::FlightPhase p = s_.flight->phase();
  log("flight_control/phase", true, [&] { return std::pair{std::string(), std::string(phaseText(p))}; });
  return p;
}

bool LoggedServices::setpointReached(const services::SetpointTolerance& t) const {
  const bool reached = s_.flight->setpointReached(t);
  log("flight_control/setpoint_reached", true, [&] {
    return std::pair{"position " + formatNumber(t.position) + " velocity " + formatNumber(t.velocity) + " yaw " +
                         formatNumber(t.yaw) + " hold " + formatNumber(t.hold_time),
                     std::string(reached ? "reached" : "not reached")};
  });
  return reached;
}

// ---- localization ---------------------------------------------------------------------------

services::LocalizationEstimate LoggedServices::estimate() const {
  services::LocalizationEstimate e = s_.localization->estimate();
  log("localization/estimate", true, [&] {
    return std::pair{std::string(), std::string(toString(e.health)) + " position " +
                                        formatVector(e.state.pose.position) + " sigma " +
                                        formatNumber(e.position_sigma)};
  });
  return e;
}

// ---- fruit map ------------------------------------------------------------------------------

std::vector<services::FruitInstance> LoggedServices::instances() const {
  std::vector<services::FruitInstance> v = s_.fruit_map->instances(false);
  log("fruit_map/instances", true, [&] {
    return std::pair{std::string("confirmed"), std::to_string(v.size()) + " instances"};
  });
  return v;
}

std::optional<services::FruitInstance> LoggedServices::instance(int id) const {
  std::optional<services::FruitInstance> f = s_.fruit_map->instance(id);
  log("fruit_map/instance", f.has_value(), [&] {
    return std::pair{
        "id " + std::to_string(id),
        f ? std::string(toString(f->state)) + " at " + formatVector(f->position) : std::string("unknown id")};
  });
  return f;
}

std::optional<int> LoggedServices::selectTarget(const services::TargetQuery& q) const {
  auto request = [&] {
    return "policy " + q.policy + " viewpoint " + formatVector(q.viewpoint) + " vehicle " + formatVector(q.vehicle) +
           " max_range " + formatNumber(q.max_range);
  };
  std::optional<int> id;
  try {
    id = s_.fruit_map->selectTarget(q);
  } catch (const std::exception& e) {
    log("fruit_map/select_target", false, [&] { return std::pair{request(), std::string(e.what())}; });
    throw;
  }
  log("fruit_map/select_target", true, [&] {
    return std::pair{request(), id ? "id " + std::to_string(*id) : std::string("none")};
  });
  return id;
}

bool LoggedServices::markState(int id, services::FruitState state) {
  const bool ok = s_.fruit_map->markState(id, state);
  log("fruit_map/mark_state", ok, [&] {
    return std::pair{"id " + std::to_string(id) + " " + toString(state), std::string(ok ? "marked" : "unknown id")};
  });
  return ok;
}

// ---- perception -----------------------------------------------------------------------------

void LoggedServices::setMapping(bool on) {
  s_.perception->setMapping(on);
  log("perception/set_mapping", true, [&] { return std::pair{std::string(on ? "on" : "off"), std::string()}; });
}

void LoggedServices::setMinConfidence(double c) {
  s_.perception->setMinConfidence(c);
  log("perception/set_min_confidence", true, [&] { return std::pair{formatNumber(c), std::string()}; });
}

services::PerceptionStatus LoggedServices::perceptionStatus() const {
  const services::PerceptionStatus st = s_.perception->status();
  log("perception/status", true, [&] {
    return std::pair{std::string(), std::to_string(st.frames) + " frames, " + std::to_string(st.detections_last_frame) +
                                        " detections"};
  });
  return st;
}

bool LoggedServices::track(int id) {
  const bool ok = s_.perception->track(id);
  log("perception/track", ok, [&] {
    return std::pair{"id " + std::to_string(id), std::string(ok ? "tracking" : "unknown id")};
  });
  return ok;
}

void LoggedServices::stopTracking() {
  s_.perception->stopTracking();
  log("perception/stop_tracking", true, [] { return std::pair{std::string(), std::string()}; });
}

services::TargetEstimate LoggedServices::target() const {
  services::TargetEstimate t = s_.perception->target();  // returned: not const, so it moves
  log("perception/target", t.source != services::TargetSource::kNone, [&] {
    return std::pair{std::string(), std::string(toString(t.source)) + " at " + formatVector(t.position) + " lost " +
                                        std::to_string(t.frames_lost)};
  });
  return t;
}

// ---- gripper --------------------------------------------------------------------------------

void LoggedServices::openGripper() {
  s_.gripper->open();
  log("gripper/open", true, [] { return std::pair{std::string(), std::string()}; });
}

void LoggedServices::closeGripper() {
  s_.gripper->close();
  log("gripper/close", true, [] { return std::pair{std::string(), std::string()}; });
}

void LoggedServices::setStroke(double stroke) {
  s_.gripper->setStroke(stroke);
  log("gripper/set_stroke", true, [&] { return std::pair{formatNumber(stroke), std::string()}; });
}

services::GripperStatus LoggedServices::gripperStatus() const {
  const services::GripperStatus st = s_.gripper->status();
  log("gripper/status", true, [&] {
    return std::pair{std::string(), std::string(toString(st.state)) + " stroke " + formatNumber(st.stroke)};
  });
  return st;
}

void LoggedServices::freezeGripper() {
  setStroke(gripperStatus().stroke);
}

// ---- safety ---------------------------------------------------------------------------------

bool LoggedServices::killSwitchPressed() const {
  const bool pressed = s_.kill_switch->pressed();
  log("kill_switch/pressed", true, [&] {
    return std::pair{std::string(), std::string(pressed ? "pressed" : "released")};
  });
  return pressed;
}

services::BatteryState LoggedServices::battery() const {
  const services::BatteryState b = s_.battery->battery();
  log("battery/state", true, [&] {
    return std::pair{std::string(), formatNumber(b.state_of_charge * 100.0) + " % " + formatNumber(b.voltage) + " V"};
  });
  return b;
}

// ---- rig search -----------------------------------------------------------------------------

void LoggedServices::configureSearch(const services::RigRegion& r, const services::SearchParams& p) {
  s_.search->configure(r, p);
  log("search/configure", true, [&] {
    return std::pair{"face x " + formatNumber(r.face_x) + " y " + formatNumber(r.y_min) + ".." + formatNumber(r.y_max) +
                         " z " + formatNumber(r.z_min) + ".." + formatNumber(r.z_max) + " standoff " +
                         formatNumber(p.standoff),
                     std::string()};
  });
}

void LoggedServices::observeFrom(const services::Pose& vehicle) {
  s_.search->observeFrom(vehicle);
  log("search/observe", true, [&] {
    return std::pair{formatVector(vehicle.position), "coverage " + formatNumber(s_.search->status().coverage)};
  });
}

std::optional<services::Viewpoint> LoggedServices::nextViewpoint(const services::Pose& from) {
  auto v = s_.search->nextViewpoint(from);
  log("search/next_viewpoint", true, [&] {
    return std::pair{formatVector(from.position), v ? formatVector(v->position) : "none: " + s_.search->status().ended};
  });
  return v;
}

services::SearchStatus LoggedServices::searchStatus() const {
  return s_.search->status();
}

}  // namespace dronebee::leaf_support
