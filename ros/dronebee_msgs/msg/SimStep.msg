# End of one simulated control period (lockstep): published after that period's sensor messages,
# with how many went out on each topic, so the mission side knows when it has them all (topics
# travel on separate connections and may arrive in any interleaving).
time stamp               # simulated time now: the start of the next control period
uint32 imu               # sensor_msgs/Imu
uint32 poses             # geometry_msgs/PoseWithCovarianceStamped of the SLAM-like pose sensor
uint32 gripper_feedback  # dronebee_msgs/GripperFeedback
uint32 rgbd              # frames: one sensor_msgs/Image each on color and depth
uint32 battery           # sensor_msgs/BatteryState
uint32 truth             # dronebee_msgs/SimTruth (ground truth for the report)
string crash             # non-empty: the vehicle crashed ("crash: ..."), the simulator stops
