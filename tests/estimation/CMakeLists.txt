dronebee_gtest(test_estimation
  SOURCES
    test_ekf_synthetic.cpp
    test_ekf_timeline.cpp
    test_ekf_euroc.cpp
    test_ekf_config.cpp
  LIBS dronebee_estimation
  LABELS unit)
