# The attitude/thrust setpoint of one control period, as a DJI-class flight controller takes it
# (DJI OSDK's roll-pitch-yaw(rate)-thrust mode), plus arming. dronebee_mission -> dronebee_sim.
uint8 YAW_ANGLE=0
uint8 YAW_RATE=1
std_msgs/Header header   # stamp = the control period's start (sim time); frame_id = body FLU
float64 roll             # rad, about body x (FLU), limit +-35 deg
float64 pitch            # rad, about body y (FLU), limit +-35 deg
float64 yaw              # rad (YAW_ANGLE, world ENU) or rad/s (YAW_RATE)
uint8 yaw_mode
float64 thrust_percent   # 0..100 collective
bool valid               # false until localization is initialized: keep the previous setpoint
bool armed               # motors on (idling or flying)
