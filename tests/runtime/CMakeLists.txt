# Runtime pieces that need no flight: the experiments' result formats, the mission report's
# assembly from the tree's transitions and the simulator's truth.
dronebee_gtest(test_runtime SOURCES test_harvest_experiments_json.cpp test_telemetry_csv.cpp test_mission_report.cpp test_mission_config.cpp LIBS dronebee_experiments dronebee_runtime_sim dronebee_slam LABELS unit)
