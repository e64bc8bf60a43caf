dronebee_gtest(test_control
  SOURCES
    test_tmaf.cpp
    test_tmaf_shipped_gains.cpp
    test_da_style_thrust.cpp
    test_lee_attitude.cpp
    test_axis_controller.cpp
    test_straight_line_trajectory.cpp
    test_flight_controller.cpp
    test_horizontal_lag.cpp
    test_control_config.cpp
    test_setpoint_monitor.cpp
    test_gripper_judge.cpp
  LIBS dronebee_control
  LABELS unit)

# The control experiments (experiments/, dronebee_experiments) in the simulator with the EKF in
# the loop: shortened runs, checked for determinism and for the figures they report.
if(TARGET dronebee_experiments)
  dronebee_gtest(test_control_experiments
    SOURCES test_control_experiments.cpp
    LIBS dronebee_experiments
    LABELS integration)
endif()
