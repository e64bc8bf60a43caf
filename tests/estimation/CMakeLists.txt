dronebee_gtest(test_estimation
  SOURCES
    test_ekf_synthetic.cpp
    test_ekf_timeline.cpp
    test_ekf_euroc.cpp
    test_ekf_config.cpp
  LIBS dronebee_estimation
  LABELS unit)

# The fruit instance map, its occupancy and target selection.
dronebee_gtest(test_fruit_map
  SOURCES
    test_fruit_map.cpp
    test_target_selection.cpp
  LIBS dronebee_estimation
  LABELS unit)

# The stereo visual SLAM (its own library).
add_subdirectory(slam)
