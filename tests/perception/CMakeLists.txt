# Tests of perception/: rendered frames from the simulator where apples must be known.
dronebee_gtest(test_perception
  SOURCES
    test_color_detector.cpp
    test_color_tracker.cpp
    test_depth_centroid.cpp
  LIBS dronebee_experiments dronebee_perception dronebee_sim
  LABELS unit)
