dronebee_gtest(test_conditions
  SOURCES
    test_conditions.cpp
  LIBS dronebee_runtime dronebee_actions dronebee_conditions
  LABELS conditions)
