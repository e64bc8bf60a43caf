#include "sim/config_loader.hpp"

#include <cmath>

#include "config/yaml_reader.hpp"

namespace dronebee::sim {

using config::YamlReader;
using Section = YamlReader::Section;
constexpr double kDeg = M_PI / 180.0;

namespace {

PulseShape parseShape(const Section& s) {
  const std::string shape = s.text("shape", "rectangle");
  if (shape == "rectangle") return PulseShape::kRectangle;
  if (shape == "half_sine") return PulseShape::kHalfSine;
  if (shape == "triangle") return PulseShape::kTriangle;
  s.fail("shape", "unknown shape '" + shape + "' (rectangle, half_sine, triangle)");
}

ForcePulse readForcePulse(const Section& s) {
  ForcePulse p;
  p.start = bt::fromSeconds(s.number("start", 0.0, 1e6));
  p.duration = s.number("duration", 1e-3, 1e3);
  p.magnitude = s.has("magnitude") ? s.number("magnitude", 0.0, 1e4) : 15.0;
  p.direction = s.vec3("direction");
  if (p.direction.norm() < 1e-9) s.fail("direction", "must not be zero");
  p.shape = parseShape(s);
  return p;
}

}  // namespace

WorldParams loadWorldParams(const std::string& path) {
  YamlReader file(path);
  const Section root = file.root();
  WorldParams w;
  w.source = path;
  w.name = root.text("name", path);

  const Section room = root.section("room");
  w.room.x_min = room.number("x_min");
  w.room.x_max = room.number("x_max");
  w.room.y_min = room.number("y_min");
  w.room.y_max = room.number("y_max");
  w.room.height = room.number("height", 1.0, 50.0);
  if (w.room.x_max <= w.room.x_min + 1.0) room.fail("x_max", "room must be wider than 1 m in x");
  if (w.room.y_max <= w.room.y_min + 1.0) room.fail("y_max", "room must be wider than 1 m in y");

  const Section rig = root.section("rig");
  w.rig.front_x = rig.number("front_x", 0.3, 100.0);
  w.rig.width = rig.number("width", 0.2, 50.0);
  w.rig.depth = rig.number("depth", 0.05, 10.0);
  w.rig.height = rig.number("height", 0.2, 10.0);
  w.rig.post_size = rig.number("post_size", 0.005, 0.5);
  w.rig.trellis_bottom = rig.number("trellis_bottom", 0.0, w.rig.height);
  w.rig.batten_width = rig.number("batten_width", 0.002, 0.5);
  w.rig.batten_thickness = rig.number("batten_thickness", 0.002, 0.5);
  w.rig.batten_spacing = rig.number("batten_spacing", 0.02, 5.0);
  w.rig.leaf_count = rig.integer("leaf_count", 0, 100000);
  w.rig.leaf_length = rig.number("leaf_length", 0.005, 1.0);
  w.rig.leaf_width = rig.number("leaf_width", 0.002, 1.0);
  w.rig.region_bottom = rig.number("region_bottom", 0.0, w.rig.height);
  w.rig.region_width = rig.number("region_width", 0.1, w.rig.width);
  w.rig.region_height = rig.number("region_height", 0.05, w.rig.height - w.rig.region_bottom);
  if (w.rig.front_x + w.rig.depth >= w.room.x_max) rig.fail("front_x", "rig does not fit in the room");

  const Section ap = root.section("apples");
  w.apples.count = ap.integer("count", 0, 1000);
  w.apples.radius_min = ap.number("radius_min", 0.005, 0.5);
  w.apples.radius_max = ap.number("radius_max", w.apples.radius_min, 0.5);
  w.apples.mass_min = ap.number("mass_min", 0.001, 10.0);
  w.apples.mass_max = ap.number("mass_max", w.apples.mass_min, 10.0);
  w.apples.min_separation = ap.number("min_separation", 0.0, 5.0);
  w.apples.edge_bias = ap.number("edge_bias", 0.0, 1.0);
  w.apples.occluded_fraction = ap.number("occluded_fraction", 0.0, 1.0);
  w.apples.stem_length = ap.number("stem_length", 0.0, 1.0);
  w.apples.stem_stiffness = ap.number("stem_stiffness", 1.0, 1e6);
  w.apples.stem_damping_ratio = ap.number("stem_damping_ratio", 0.0, 10.0);
  w.apples.detach_force = ap.number("detach_force", 0.0, 1e4);
  w.apples.standoff = ap.number("standoff", 0.0, 1.0);

  w.takeoff = root.vec3("takeoff", Eigen::Vector3d::Zero());
  // A take-off point outside the room (or in the rig) would fly through walls the simulator does
  // not model: the mission would "succeed" without ever facing the rig.
  if (w.takeoff.x() <= w.room.x_min || w.takeoff.x() >= w.room.x_max || w.takeoff.y() <= w.room.y_min ||
      w.takeoff.y() >= w.room.y_max || w.takeoff.z() < 0.0 || w.takeoff.z() >= w.room.height)
    root.fail("takeoff", "take-off point is outside the room");
  if (w.takeoff.x() >= w.rig.front_x - 0.5)
    root.fail("takeoff", "take-off point must be at least 0.5 m in front of the rig (front_x)");
  w.takeoff_yaw = root.number("takeoff_yaw_deg", 0.0) * kDeg;
  w.delivery = root.vec3("delivery", w.delivery);
  w.delivery_radius = root.number("delivery_radius", w.delivery_radius);

  if (root.has("turbulence")) {
    const Section t = root.section("turbulence");
    w.turbulence.enabled = t.boolean("enabled", true);
    w.turbulence.mean_wind = t.vec3("mean_wind", Eigen::Vector3d::Zero());
    w.turbulence.sigma = t.vec3("sigma");
    w.turbulence.length_scale = t.vec3("length_scale");
    if ((w.turbulence.sigma.array() < 0).any()) t.fail("sigma", "must be non-negative");
    if ((w.turbulence.length_scale.array() <= 0).any()) t.fail("length_scale", "must be positive");
    w.turbulence.min_airspeed = t.number("min_airspeed", 0.01, 100.0);
    w.turbulence.near_trellis_gain = t.number("near_trellis_gain", 0.0, 100.0);
    w.turbulence.near_trellis_decay = t.number("near_trellis_decay", 1e-3, 100.0);
  } else {
    w.turbulence.enabled = false;
  }
  if (root.has("rotor_wash")) {
    const Section r = root.section("rotor_wash");
    w.wash.induced_velocity = r.number("induced_velocity", 0.0, 100.0);
    w.wash.radius = r.number("radius", 0.0, 100.0);
    w.wash.drag_coeff = r.number("drag_coeff", 0.0, 10.0);
    w.wash.fluctuation = r.number("fluctuation", 0.0, 10.0);
  }
  for (const Section& s : root.list("force_pulses")) w.pulses.push_back(readForcePulse(s));
  file.finish();
  return w;
}

}  // namespace dronebee::sim
