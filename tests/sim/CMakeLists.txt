# Tests of the embedded simulator (deterministic; no sleeps, no timing assertions).
dronebee_gtest(test_sim
  SOURCES
    test_physics.cpp
    test_sensors.cpp
    test_gripper.cpp
    test_config.cpp
    test_determinism.cpp
    test_render.cpp
    test_stick_apple.cpp
  LIBS dronebee_sim
  LABELS sim)
