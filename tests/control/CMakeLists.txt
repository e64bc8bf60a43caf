dronebee_gtest(test_control
  SOURCES
    test_tmaf.cpp
    test_da_style_thrust.cpp
    test_lee_attitude.cpp
    test_axis_controller.cpp
    test_flight_controller.cpp
    test_control_config.cpp
  LIBS dronebee_control
  LABELS unit)
