#include "description/description_files.hpp"

#include <cmath>

#include "config/yaml_reader.hpp"

namespace dronebee::description {

using config::YamlReader;
using Section = YamlReader::Section;

namespace {

constexpr double kDeg = M_PI / 180.0;

using config::Bound;

/// A part with mass; its inertia about its CoM must be > 0 on every axis where `solid` (the
/// airframe: the rigid body's inertia must be invertible), >= 0 otherwise (a slender arm).
RigidPart readPart(const Section& s, const std::string& name, bool solid) {
  RigidPart p;
  p.name = name;
  p.mass = s.number("mass", Bound::aboveUpTo(0.0, 100.0));
  p.com = s.vec3("com");
  p.inertia = s.vec3("inertia", solid ? Bound::aboveUpTo(0.0, 100.0) : Bound::closed(0.0, 100.0)).asDiagonal();
  return p;
}

}  // namespace

VehicleParams loadVehicleParams(const std::string& path) {
  YamlReader file(path);
  const Section root = file.root();
  VehicleParams v;
  v.source = path;
  v.airframe = readPart(root.section("airframe"), "airframe", true);
  v.gripper = readPart(root.section("gripper"), "gripper", false);

  const Section r = root.section("rotors");
  v.rotors.positions = r.points("positions", 3);
  for (double s : r.numbers("spin")) {
    if (s != 1.0 && s != -1.0) r.fail("spin", "each entry must be 1 or -1");
    v.rotors.spin.push_back(static_cast<int>(s));
  }
  if (v.rotors.spin.size() != v.rotors.positions.size()) r.fail("spin", "one entry per rotor position");
  for (std::size_t i = 0; i < v.rotors.positions.size(); ++i)
    if (v.rotors.positions[i].head<2>().norm() < 0.01)
      r.fail("positions", "rotor " + std::to_string(i) +
                              " sits on the centre (an arm length under 1 cm gives no roll or pitch torque)");
  v.rotors.thrust_coeff = r.number("thrust_coeff", 1e-9, 1.0);
  v.rotors.torque_coeff = r.number("torque_coeff", Bound::aboveUpTo(0.0, 1.0));  // 0: no yaw torque
  v.rotors.max_speed = r.number("max_speed", 1.0, 1e5);
  v.rotors.idle_speed = r.number("idle_speed", 0.0, v.rotors.max_speed);
  v.rotors.tau_up = r.number("tau_up", 1e-4, 10.0);
  v.rotors.tau_down = r.number("tau_down", 1e-4, 10.0);
  v.rotors.rotor_drag_coeff = r.number("rotor_drag_coeff", 0.0, 1.0);
  v.rotors.reference_voltage = r.number("reference_voltage", 1.0, 100.0);

  const Section b = root.section("battery");
  v.battery.cells = b.integer("cells", 1, 24);
  v.battery.capacity_ah = b.number("capacity_ah", 1e-3, 1000.0);
  v.battery.internal_resistance = b.number("internal_resistance", 0.0, 10.0);
  v.battery.initial_soc = b.number("initial_soc", 0.0, 1.0);
  v.battery.powertrain_efficiency = b.number("powertrain_efficiency", 0.05, 1.0);
  v.battery.avionics_power = b.number("avionics_power", 0.0, 1e4);
  v.battery.soc_table = b.numbers("soc");
  v.battery.ocv_per_cell = b.numbers("ocv_per_cell");
  if (v.battery.soc_table.size() < 2 || v.battery.soc_table.size() != v.battery.ocv_per_cell.size()) {
    b.fail("ocv_per_cell", "needs as many entries as soc (at least 2)");
  }
  for (std::size_t i = 1; i < v.battery.soc_table.size(); ++i) {
    if (v.battery.soc_table[i] <= v.battery.soc_table[i - 1]) b.fail("soc", "must be strictly ascending");
    if (v.battery.ocv_per_cell[i] < v.battery.ocv_per_cell[i - 1]) b.fail("ocv_per_cell", "must not decrease");
  }

  const Section a = root.section("aero");
  v.aero.air_density = a.number("air_density", Bound::aboveUpTo(0.0, 10.0));
  v.aero.drag_area = a.vec3("drag_area", Bound::closed(0.0, 100.0));

  const Section ap = root.section("autopilot");
  v.autopilot.max_tilt = ap.number("max_tilt_deg", 1.0, 89.0) * kDeg;
  v.autopilot.max_yaw_rate = ap.number("max_yaw_rate_deg", 1.0, 2000.0) * kDeg;
  // Without a proportional term on every axis the inner loop cannot hold the attitude.
  v.autopilot.attitude_kp = ap.vec3("attitude_kp", Bound::aboveUpTo(0.0, 1000.0));
  v.autopilot.rate_kp = ap.vec3("rate_kp", Bound::aboveUpTo(0.0, 1000.0));
  v.autopilot.rate_ki = ap.vec3("rate_ki", Bound::closed(0.0, 1000.0));
  v.autopilot.rate_kd = ap.has("rate_kd") ? ap.vec3("rate_kd", Bound::closed(0.0, 1000.0)) : Eigen::Vector3d::Zero();
  v.autopilot.integrator_limit = ap.number("integrator_limit", 0.0, 100.0);

  const Section j = root.section("jaw");
  v.jaw.jaw_center = j.vec3("jaw_center");
  v.jaw.stroke_max = j.number("stroke_max", 1e-3, 1.0);
  v.jaw.speed = j.number("speed", 1e-4, 10.0);
  v.jaw.feedback_v_min = j.number("feedback_v_min");
  v.jaw.feedback_v_max = j.number("feedback_v_max");
  if (v.jaw.feedback_v_max <= v.jaw.feedback_v_min) j.fail("feedback_v_max", "must exceed feedback_v_min");
  v.jaw.adc_bits = j.integer("adc_bits", 4, 24);
  v.jaw.feedback_noise = j.number("feedback_noise", 0.0, 10.0);
  v.jaw.feedback_rate_hz = j.number("feedback_rate_hz", 0.1, 1000.0);
  v.jaw.jaw_open_radius = j.number("jaw_open_radius", 1e-3, 1.0);
  v.jaw.jaw_closed_radius = j.number("jaw_closed_radius", 0.0, v.jaw.jaw_open_radius);
  v.jaw.finger_length = j.number("finger_length", 1e-3, 1.0);
  v.jaw.full_capture_offset = j.number("full_capture_offset", 0.0, 1.0);
  v.jaw.grip_force_full = j.number("grip_force_full", 0.0, 1e4);
  v.jaw.grip_force_partial = j.number("grip_force_partial", 0.0, 1e4);
  v.jaw.release_margin = j.number("release_margin", 0.0, v.jaw.stroke_max);
  v.jaw.trellis_stiffness = j.number("trellis_stiffness", 0.0, 1e7);
  v.jaw.trellis_damping = j.number("trellis_damping", 0.0, 1e6);

  const Section g = root.section("ground");
  v.ground.feet = g.points("feet", 3);
  v.ground.stiffness = g.number("stiffness", Bound::aboveUpTo(0.0, 1e8));  // 0: the feet sink through the floor
  v.ground.damping = g.number("damping", 0.0, 1e6);
  v.ground.friction = g.number("friction", 0.0, 5.0);
  v.ground.friction_damping = g.number("friction_damping", 0.0, 1e6);
  v.imu_position = root.vec3("imu_position", Eigen::Vector3d::Zero());
  file.finish();
  return v;
}

namespace {

CameraParams readCamera(const Section& s, double read_noise) {
  CameraParams c;
  c.intrinsics.width = s.integer("width", 8, 10000);
  c.intrinsics.height = s.integer("height", 8, 10000);
  const std::vector<double> k = s.numbers("intrinsics");
  if (k.size() != 4) s.fail("intrinsics", "expected [fx, fy, cx, cy]");
  if (k[0] <= 0 || k[1] <= 0) s.fail("intrinsics", "focal lengths must be positive");
  c.intrinsics.fx = k[0];
  c.intrinsics.fy = k[1];
  c.intrinsics.cx = k[2];
  c.intrinsics.cy = k[3];
  const std::vector<double> d = s.numbers("distortion");
  if (d.size() != 4 && d.size() != 5) s.fail("distortion", "expected [k1, k2, p1, p2(, k3)]");
  c.intrinsics.k1 = d[0];
  c.intrinsics.k2 = d[1];
  c.intrinsics.p1 = d[2];
  c.intrinsics.p2 = d[3];
  c.intrinsics.k3 = d.size() == 5 ? d[4] : 0.0;
  c.position = s.vec3("position");
  const double yaw = s.number("yaw_deg", 0.0) * kDeg;
  const double pitch_down = s.number("pitch_down_deg", 0.0) * kDeg;
  // Camera axes in the body frame for a forward-looking camera: x_c = -y_b, y_c = -z_b, z_c = x_b.
  Eigen::Matrix3d base;
  base.col(0) = -Eigen::Vector3d::UnitY();
  base.col(1) = -Eigen::Vector3d::UnitZ();
  base.col(2) = Eigen::Vector3d::UnitX();
  // Positive pitch about body +y turns the nose (and the camera) down in FLU.
  const Eigen::Matrix3d camera_to_body =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_down, Eigen::Vector3d::UnitY()))
          .toRotationMatrix() *
      base;
  c.body_to_camera = Eigen::Quaterniond(camera_to_body.transpose());
  c.read_noise = read_noise;
  return c;
}

}  // namespace

SensorParams loadSensorParams(const std::string& path) {
  YamlReader file(path);
  const Section root = file.root();
  SensorParams p;
  p.source = path;

  const Section imu = root.section("imu");
  p.imu.rate_hz = imu.number("rate_hz", 1.0, 10000.0);
  p.imu.gyro_noise_density = imu.number("gyro_noise_density", 0.0, 1.0);
  p.imu.gyro_random_walk = imu.number("gyro_random_walk", 0.0, 1.0);
  p.imu.gyro_turn_on_bias = imu.number("gyro_turn_on_bias", 0.0, 1.0);
  p.imu.accel_noise_density = imu.number("accel_noise_density", 0.0, 10.0);
  p.imu.accel_random_walk = imu.number("accel_random_walk", 0.0, 10.0);
  p.imu.accel_turn_on_bias = imu.number("accel_turn_on_bias", 0.0, 10.0);
  p.imu.vibration_accel = imu.number("vibration_accel", 0.0, 100.0);
  p.imu.vibration_gyro = imu.number("vibration_gyro", 0.0, 10.0);
  p.imu.accel_range = imu.number("accel_range_g", 1.0, 100.0) * 9.80665;
  p.imu.gyro_range = imu.number("gyro_range_dps", 10.0, 10000.0) * kDeg;

  const Section ps = root.section("pose_sensor");
  p.pose.rate_hz = ps.number("rate_hz", 0.1, 1000.0);
  p.pose.latency_min = ps.number("latency_min", 0.0, 10.0);
  p.pose.latency_max = ps.number("latency_max", p.pose.latency_min, 10.0);
  p.pose.position_noise = ps.number("position_noise", 0.0, 10.0);
  p.pose.attitude_noise = ps.number("attitude_noise_deg", 0.0, 90.0) * kDeg;
  p.pose.drift_random_walk = ps.number("drift_random_walk", 0.0, 10.0);
  p.pose.dropout_rate = ps.number("dropout_rate", 0.0, 100.0);
  p.pose.dropout_min = ps.number("dropout_min", 0.0, 100.0);
  p.pose.dropout_max = ps.number("dropout_max", p.pose.dropout_min, 100.0);

  const Section st = root.section("stereo");
  p.stereo.enabled = st.boolean("enabled", true);
  p.stereo.draw_vehicle = st.boolean("draw_vehicle", false);
  p.stereo.rate_hz = st.number("rate_hz", 0.1, 1000.0);
  p.stereo.skew = st.number("skew", StereoParams::kSkewBound);
  const double stereo_noise = st.number("read_noise", 0.0, 100.0);
  p.stereo.cam0 = readCamera(st.section("cam0"), stereo_noise);
  p.stereo.cam1 = readCamera(st.section("cam1"), stereo_noise);

  const Section rg = root.section("rgbd");
  p.rgbd.enabled = rg.boolean("enabled", true);
  p.rgbd.draw_vehicle = rg.boolean("draw_vehicle", true);
  p.rgbd.rate_hz = rg.number("rate_hz", 0.1, 1000.0);
  p.rgbd.color = readCamera(rg.section("color"), rg.number("read_noise", 0.0, 100.0));
  const Section d = rg.section("depth");
  p.rgbd.depth.coeff = d.number("coeff", 0.0, 10.0);
  p.rgbd.depth.min_depth = d.number("min_depth", 0.0, 100.0);
  p.rgbd.depth.max_depth = d.number("max_depth", Bound::aboveUpTo(p.rgbd.depth.min_depth, 1000.0));
  p.rgbd.depth.edge_threshold = d.number("edge_threshold", 0.0, 100.0);
  p.rgbd.depth.edge_invalid_prob = d.number("edge_invalid_prob", 0.0, 1.0);
  p.rgbd.depth.edge_flying_prob = d.number("edge_flying_prob", 0.0, 1.0 - p.rgbd.depth.edge_invalid_prob);
  p.rgbd.depth.dropout_prob = d.number("dropout_prob", 0.0, 1.0);
  file.finish();
  return p;
}

}  // namespace dronebee::description
