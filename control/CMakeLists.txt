find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# Thrust laws (TMAF, DA-style), Lee attitude, per-axis outer loop, the flight-control service,
# the gripper judged from its stroke feedback.
dronebee_library(dronebee_control
  SOURCES
    force_limits.cpp
    tmaf.cpp
    da_style_thrust.cpp
    lee_attitude.cpp
    axis_controller.cpp
    straight_line_trajectory.cpp
    setpoint_monitor.cpp
    flight_controller_config.cpp
    flight_controller.cpp
    gripper_judge.cpp
  PUBLIC_LIBS dronebee_services Eigen3::Eigen
  PRIVATE_LIBS dronebee_config yaml-cpp)
