# Whole missions in the simulator (slow: minutes of simulated flight each).
if(TARGET dronebee_runtime)
  dronebee_gtest(test_sim_missions SOURCES test_sim_missions.cpp LIBS dronebee_runtime_sim LABELS integration)
  dronebee_gtest(test_servo_experiment SOURCES test_servo_experiment.cpp LIBS dronebee_experiments LABELS integration)
endif()
