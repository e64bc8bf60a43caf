find_package(tinyxml2 REQUIRED)
dronebee_gtest(test_actions
  SOURCES
    test_flight_leaves.cpp
    test_fly_to_leaves.cpp
    test_gripper_leaves.cpp
    test_preshape_jaw.cpp
    test_fruit_leaves.cpp
    test_visual_servo.cpp
    test_hold_standoff.cpp
    test_next_viewpoint.cpp
    test_registration.cpp
  LIBS dronebee_runtime dronebee_actions dronebee_conditions tinyxml2::tinyxml2
  LABELS actions)
