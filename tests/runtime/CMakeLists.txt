# Runtime pieces that need no flight: the experiments' result formats.
dronebee_gtest(test_runtime SOURCES test_harvest_experiments_json.cpp test_telemetry_csv.cpp LIBS dronebee_runtime LABELS unit)
