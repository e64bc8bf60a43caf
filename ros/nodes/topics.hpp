#pragma once
// The topics of the dronebee_sim / dronebee_mission pair (all under /dronebee, the recorder's
// prefix, so a bag of a live run and a bag of `dronebee run --bag` read the same way).
namespace dronebee::ros::topics {

// dronebee_sim -> dronebee_mission (sensors, as the drone's drivers would publish them)
inline constexpr const char* kImu = "/dronebee/imu";                      // sensor_msgs/Imu
inline constexpr const char* kSlamLikePose = "/dronebee/slam_like_pose";  // geometry_msgs/PoseWithCovarianceStamped
inline constexpr const char* kColor = "/dronebee/rgbd/color/image_raw";   // sensor_msgs/Image rgb8
inline constexpr const char* kDepth = "/dronebee/rgbd/depth/image_raw";   // sensor_msgs/Image 32FC1, registered
inline constexpr const char* kCameraInfo = "/dronebee/rgbd/color/camera_info";  // sensor_msgs/CameraInfo
inline constexpr const char* kGripperFeedback = "/dronebee/gripper/feedback";   // dronebee_msgs/GripperFeedback
inline constexpr const char* kBattery = "/dronebee/battery";                    // sensor_msgs/BatteryState
inline constexpr const char* kTruePose = "/dronebee/vehicle/true_pose";  // geometry_msgs/PoseStamped (ground truth)
inline constexpr const char* kSimStep = "/dronebee/sim/step";            // dronebee_msgs/SimStep (lockstep)
inline constexpr const char* kSimTruth = "/dronebee/sim/truth";          // std_msgs/String JSON, latched, at the end
inline constexpr const char* kSimPeriodTruth = "/dronebee/sim/period_truth";  // dronebee_msgs/SimTruth, every period

// dronebee_mission -> dronebee_sim (commands)
inline constexpr const char* kAttitudeCommand = "/dronebee/command/attitude";  // dronebee_msgs/AttitudeCommand
inline constexpr const char* kGripperCommand = "/dronebee/gripper/command";    // std_msgs/Float64, stroke target m
inline constexpr const char* kControlStep = "/dronebee/mission/step";          // dronebee_msgs/ControlStep (lockstep)

// dronebee_mission outputs
inline constexpr const char* kEstimatedPose = "/dronebee/vehicle/estimated_pose";  // geometry_msgs/PoseStamped
inline constexpr const char* kOdometry = "/dronebee/odometry";                     // nav_msgs/Odometry
inline constexpr const char* kFruitMap = "/dronebee/fruit_map";                    // visualization_msgs/MarkerArray
inline constexpr const char* kDetections = "/dronebee/detections";                 // dronebee_msgs/FruitDetections
inline constexpr const char* kMissionReport = "/dronebee/mission_report";  // dronebee_msgs/MissionReport, latched
// dronebee_mission input
inline constexpr const char* kKillSwitch =
    "/dronebee/kill_switch";  // std_msgs/Bool (true = pressed, latched by the node)

}  // namespace dronebee::ros::topics
