#pragma once
// The stack's value types <-> standard ROS messages (and dronebee_msgs where no standard one fits).
// Lossless where the message allows it (float64 fields, integer-nanosecond stamps, rgb8 / 32FC1
// images), so the ROS pair of nodes feeds the onboard core the same numbers as SimMission does.
// Includes ROS headers: for .cpp files of the ROS layer only.
#include <dronebee_msgs/AttitudeCommand.h>
#include <dronebee_msgs/FruitDetections.h>
#include <dronebee_msgs/GripperFeedback.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/BatteryState.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "services/attitude_command.hpp"
#include "services/battery_state.hpp"
#include "services/fruit_detector.hpp"
#include "services/fruit_map.hpp"
#include "services/geometry.hpp"
#include "services/gripper_feedback.hpp"
#include "services/localization.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::ros {

/// Frame ids: world ENU fixed at take-off, body FLU, the RGB-D camera's optical frame.
inline constexpr const char* kWorldFrame = "world";
inline constexpr const char* kBodyFrame = "base_link";
inline constexpr const char* kCameraFrame = "rgbd_color_optical";

::ros::Time toRosTime(bt::Nanoseconds ns);
bt::Nanoseconds fromRosTime(const ::ros::Time& t);

sensor_msgs::Imu toMsg(const services::ImuSample& s);
services::ImuSample fromMsg(const sensor_msgs::Imu& m);

/// Our covariance is [position, world-frame small-angle rotation]; ROS's PoseWithCovariance is
/// [x y z, rotation about X Y Z] in the same order, so the 6x6 block maps one to one.
geometry_msgs::PoseWithCovarianceStamped toMsg(const services::PoseStamped& p);
services::PoseStamped fromMsg(const geometry_msgs::PoseWithCovarianceStamped& m);

geometry_msgs::PoseStamped toPoseMsg(bt::Nanoseconds stamp, const services::Pose& p);
/// Estimated state: pose in world, twist in body (ROS convention: child frame = body).
nav_msgs::Odometry toOdometry(const services::LocalizationEstimate& e, bt::Nanoseconds stamp);

sensor_msgs::Image toMsg(const services::Image& img);            // rgb8 / mono8
services::Image fromMsg(const sensor_msgs::Image& m);            // throws on other encodings
sensor_msgs::Image toMsg(const services::DepthImage& img);       // 32FC1, metres
services::DepthImage depthFromMsg(const sensor_msgs::Image& m);  // throws unless 32FC1
sensor_msgs::CameraInfo toCameraInfo(const services::CameraIntrinsics& k, bt::Nanoseconds stamp);

dronebee_msgs::GripperFeedback toMsg(const services::GripperFeedback& f);
services::GripperFeedback fromMsg(const dronebee_msgs::GripperFeedback& m);

/// percentage = state of charge (0..1, as sensor_msgs/BatteryState defines it). The open-circuit
/// voltage is ground truth a real pack does not report, so it does not travel.
sensor_msgs::BatteryState toMsg(const services::BatteryState& b);
services::BatteryState fromMsg(const sensor_msgs::BatteryState& m);

dronebee_msgs::AttitudeCommand toMsg(const services::AttitudeCommand& c, bool valid, bool armed);
services::AttitudeCommand fromMsg(const dronebee_msgs::AttitudeCommand& m);

/// One sphere (and a text label) per instance, green once confirmed, grey while tentative, blue
/// when picked or gone; a DELETEALL first so removed instances disappear in RViz.
visualization_msgs::MarkerArray toMarkers(const std::vector<services::FruitInstance>& fruit, bt::Nanoseconds stamp);

dronebee_msgs::FruitDetections toMsg(const std::vector<services::FruitDetection>& d, bt::Nanoseconds stamp,
                                     const std::string& detector);

}  // namespace dronebee::ros
