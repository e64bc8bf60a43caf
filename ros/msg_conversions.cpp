#include "ros/msg_conversions.hpp"

#include <cstring>
#include <stdexcept>

namespace dronebee::ros {

::ros::Time toRosTime(bt::Nanoseconds ns) {
  ::ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns < 0 ? 0 : ns));
  return t;
}
bt::Nanoseconds fromRosTime(const ::ros::Time& t) {
  return static_cast<bt::Nanoseconds>(t.toNSec());
}

namespace {

geometry_msgs::Point point(const Eigen::Vector3d& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}
geometry_msgs::Vector3 vector(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}
Eigen::Vector3d eigen(const geometry_msgs::Vector3& v) {
  return {v.x, v.y, v.z};
}
Eigen::Vector3d eigen(const geometry_msgs::Point& v) {
  return {v.x, v.y, v.z};
}
geometry_msgs::Quaternion quaternion(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}
Eigen::Quaterniond eigen(const geometry_msgs::Quaternion& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}
geometry_msgs::Pose pose(const services::Pose& p) {
  geometry_msgs::Pose m;
  m.position = point(p.position);
  m.orientation = quaternion(p.orientation);
  return m;
}
std_msgs::Header header(bt::Nanoseconds stamp, const char* frame) {
  std_msgs::Header h;
  h.stamp = toRosTime(stamp);
  h.frame_id = frame;
  return h;
}

}  // namespace

sensor_msgs::Imu toMsg(const services::ImuSample& s) {
  sensor_msgs::Imu m;
  m.header = header(s.stamp, kBodyFrame);
  m.orientation_covariance[0] = -1;  // no orientation estimate (REP 145)
  m.linear_acceleration = vector(s.accel);
  m.angular_velocity = vector(s.gyro);
  return m;
}
services::ImuSample fromMsg(const sensor_msgs::Imu& m) {
  services::ImuSample s;
  s.stamp = fromRosTime(m.header.stamp);
  s.accel = eigen(m.linear_acceleration);
  s.gyro = eigen(m.angular_velocity);
  return s;
}

geometry_msgs::PoseWithCovarianceStamped toMsg(const services::PoseStamped& p) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header = header(p.stamp, kWorldFrame);
  m.pose.pose = pose(p.pose);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) m.pose.covariance[6 * r + c] = p.covariance(r, c);
  return m;
}
services::PoseStamped fromMsg(const geometry_msgs::PoseWithCovarianceStamped& m) {
  services::PoseStamped p;
  p.stamp = fromRosTime(m.header.stamp);
  p.pose.position = eigen(m.pose.pose.position);
  p.pose.orientation = eigen(m.pose.pose.orientation);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) p.covariance(r, c) = m.pose.covariance[6 * r + c];
  return p;
}

geometry_msgs::PoseStamped toPoseMsg(bt::Nanoseconds stamp, const services::Pose& p) {
  geometry_msgs::PoseStamped m;
  m.header = header(stamp, kWorldFrame);
  m.pose = pose(p);
  return m;
}

nav_msgs::Odometry toOdometry(const services::LocalizationEstimate& e, bt::Nanoseconds stamp) {
  nav_msgs::Odometry m;
  m.header = header(stamp, kWorldFrame);
  m.child_frame_id = kBodyFrame;
  m.pose.pose = pose(e.state.pose);
  const double var = e.position_sigma * e.position_sigma;  // the estimate exposes its worst axis only
  for (int i = 0; i < 3; ++i) m.pose.covariance[7 * i] = var;
  m.twist.twist.linear = vector(e.state.pose.orientation.conjugate() * e.state.velocity);
  m.twist.twist.angular = vector(e.state.angular_velocity);
  return m;
}

sensor_msgs::Image toMsg(const services::Image& img) {
  sensor_msgs::Image m;
  m.header = header(img.stamp, kCameraFrame);
  m.width = static_cast<std::uint32_t>(img.width);
  m.height = static_cast<std::uint32_t>(img.height);
  m.encoding = img.channels == 3 ? "rgb8" : "mono8";
  m.step = static_cast<std::uint32_t>(img.width * img.channels);
  m.data = img.data;
  return m;
}
services::Image fromMsg(const sensor_msgs::Image& m) {
  services::Image img;
  if (m.encoding != "rgb8" && m.encoding != "mono8")
    throw std::invalid_argument("image encoding " + m.encoding + " (want rgb8 or mono8)");
  img.channels = m.encoding == "rgb8" ? 3 : 1;
  img.stamp = fromRosTime(m.header.stamp);
  img.width = static_cast<int>(m.width);
  img.height = static_cast<int>(m.height);
  if (m.step != m.width * img.channels) throw std::invalid_argument("image rows are padded");
  img.data = m.data;
  return img;
}
sensor_msgs::Image toMsg(const services::DepthImage& img) {
  sensor_msgs::Image m;
  m.header = header(img.stamp, kCameraFrame);
  m.width = static_cast<std::uint32_t>(img.width);
  m.height = static_cast<std::uint32_t>(img.height);
  m.encoding = "32FC1";
  m.is_bigendian = 0;
  m.step = static_cast<std::uint32_t>(img.width * sizeof(float));
  m.data.resize(img.data.size() * sizeof(float));
  std::memcpy(m.data.data(), img.data.data(), m.data.size());
  return m;
}
services::DepthImage depthFromMsg(const sensor_msgs::Image& m) {
  if (m.encoding != "32FC1") throw std::invalid_argument("depth encoding " + m.encoding + " (want 32FC1)");
  if (m.step != m.width * sizeof(float)) throw std::invalid_argument("depth rows are padded");
  services::DepthImage img;
  img.stamp = fromRosTime(m.header.stamp);
  img.width = static_cast<int>(m.width);
  img.height = static_cast<int>(m.height);
  img.data.resize(m.data.size() / sizeof(float));
  std::memcpy(img.data.data(), m.data.data(), img.data.size() * sizeof(float));
  return img;
}
sensor_msgs::CameraInfo toCameraInfo(const services::CameraIntrinsics& k, bt::Nanoseconds stamp) {
  sensor_msgs::CameraInfo m;
  m.header = header(stamp, kCameraFrame);
  m.width = static_cast<std::uint32_t>(k.width);
  m.height = static_cast<std::uint32_t>(k.height);
  m.distortion_model = "plumb_bob";
  m.D = {k.k1, k.k2, k.p1, k.p2, k.k3};
  m.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  m.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  return m;
}

dronebee_msgs::GripperFeedback toMsg(const services::GripperFeedback& f) {
  dronebee_msgs::GripperFeedback m;
  m.header = header(f.stamp, "gripper");
  m.stroke = f.stroke;
  m.feedback_volts = f.feedback_volts;
  return m;
}
services::GripperFeedback fromMsg(const dronebee_msgs::GripperFeedback& m) {
  services::GripperFeedback f;
  f.stamp = fromRosTime(m.header.stamp);
  f.stroke = m.stroke;
  f.feedback_volts = m.feedback_volts;
  return f;
}

sensor_msgs::BatteryState toMsg(const services::BatteryState& b) {
  sensor_msgs::BatteryState m;
  m.header = header(b.stamp, kBodyFrame);
  m.voltage = static_cast<float>(b.voltage);
  m.current = static_cast<float>(-b.current);  // REP: negative while discharging
  m.percentage = static_cast<float>(b.state_of_charge);
  m.power_supply_status = sensor_msgs::BatteryState::POWER_SUPPLY_STATUS_DISCHARGING;
  m.present = true;
  return m;
}
services::BatteryState fromMsg(const sensor_msgs::BatteryState& m) {
  services::BatteryState b;
  b.stamp = fromRosTime(m.header.stamp);
  b.voltage = m.voltage;
  b.current = -m.current;
  b.state_of_charge = m.percentage;
  return b;
}

dronebee_msgs::AttitudeCommand toMsg(const services::AttitudeCommand& c, bool valid, bool armed) {
  dronebee_msgs::AttitudeCommand m;
  m.header = header(c.stamp, kBodyFrame);
  m.roll = c.roll;
  m.pitch = c.pitch;
  m.yaw = c.yaw;
  m.yaw_mode = c.yaw_mode == services::YawMode::kRate ? dronebee_msgs::AttitudeCommand::YAW_RATE
                                                      : dronebee_msgs::AttitudeCommand::YAW_ANGLE;
  m.thrust_percent = c.thrust_percent;
  m.valid = valid;
  m.armed = armed;
  return m;
}
services::AttitudeCommand fromMsg(const dronebee_msgs::AttitudeCommand& m) {
  services::AttitudeCommand c;
  c.stamp = fromRosTime(m.header.stamp);
  c.roll = m.roll;
  c.pitch = m.pitch;
  c.yaw = m.yaw;
  c.yaw_mode =
      m.yaw_mode == dronebee_msgs::AttitudeCommand::YAW_RATE ? services::YawMode::kRate : services::YawMode::kAngle;
  c.thrust_percent = m.thrust_percent;
  return c;
}

visualization_msgs::MarkerArray toMarkers(const std::vector<services::FruitInstance>& fruit, bt::Nanoseconds stamp) {
  visualization_msgs::MarkerArray a;
  visualization_msgs::Marker clear;
  clear.header = header(stamp, kWorldFrame);
  clear.action = visualization_msgs::Marker::DELETEALL;
  a.markers.push_back(clear);
  for (const auto& f : fruit) {
    visualization_msgs::Marker m;
    m.header = header(stamp, kWorldFrame);
    m.ns = "fruit";
    m.id = f.id;
    m.type = visualization_msgs::Marker::SPHERE;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position = point(f.position);
    m.pose.orientation.w = 1;
    m.scale.x = m.scale.y = m.scale.z = 2 * std::max(f.radius, 0.01);
    const bool done = f.state == services::FruitState::kGrasped || f.state == services::FruitState::kDelivered ||
                      f.state == services::FruitState::kFailed;
    m.color.a = 0.9f;
    m.color.r = done ? 0.2f : f.confirmed ? 0.1f : 0.6f;
    m.color.g = done ? 0.4f : f.confirmed ? 0.8f : 0.6f;
    m.color.b = done ? 1.0f : f.confirmed ? 0.1f : 0.6f;
    a.markers.push_back(m);
    visualization_msgs::Marker t = m;
    t.ns = "fruit_label";
    t.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    t.pose.position.z += std::max(f.radius, 0.01) + 0.03;
    t.scale.x = t.scale.y = 0;
    t.scale.z = 0.04;
    t.color.r = t.color.g = t.color.b = 1.0f;
    t.text = std::to_string(f.id) + " (" + std::to_string(f.observations) + ")";
    a.markers.push_back(t);
  }
  return a;
}

dronebee_msgs::FruitDetections toMsg(const std::vector<services::FruitDetection>& d, bt::Nanoseconds stamp,
                                     const std::string& detector) {
  dronebee_msgs::FruitDetections m;
  m.header = header(stamp, kCameraFrame);
  m.detector = detector;
  for (const auto& x : d) {
    dronebee_msgs::FruitDetection o;
    o.x_min = x.x_min;
    o.y_min = x.y_min;
    o.x_max = x.x_max;
    o.y_max = x.y_max;
    o.confidence = x.confidence;
    o.center_x = x.center_x;
    o.center_y = x.center_y;
    o.radius_px = x.radius_px;
    m.detections.push_back(o);
  }
  return m;
}

}  // namespace dronebee::ros
