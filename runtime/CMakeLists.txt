# Composition: the onboard core (services, leaves, tree, tick schedule) and the simulator loop around it.
dronebee_library(dronebee_runtime
  SOURCES
    mission_config.cpp
    mission_report.cpp
    ekf_localization.cpp
    sim_gripper.cpp
    sim_safety.cpp
    perception_pipeline.cpp
    mission_core.cpp
    sim_setup.cpp
    sim_truth.cpp
    sim_mission.cpp
    telemetry_csv.cpp
    harvest_experiments.cpp
    servo_experiment.cpp
  PUBLIC_LIBS dronebee_bt dronebee_services
  PRIVATE_LIBS dronebee_actions dronebee_conditions dronebee_control dronebee_estimation
               dronebee_perception dronebee_sim yaml-cpp)
