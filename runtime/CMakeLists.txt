# Composition only: the onboard MissionCore (services, leaves, tree, tick schedule), the mission
# config, and the report assembled from its onboard and truth halves. The simulator around the
# core lives in sim/ below (its own library, so the onboard binary never links the simulator).
dronebee_library(dronebee_runtime
  SOURCES
    mission_config.cpp
    data_files.cpp
    detector_model.cpp
    mission_truth.cpp
    onboard_geometry.cpp
    mission_report.cpp
    harvest_leaves.cpp
    mission_core.cpp
  PUBLIC_LIBS dronebee_bt dronebee_services
  PRIVATE_LIBS dronebee_config dronebee_description dronebee_actions dronebee_conditions dronebee_control dronebee_estimation dronebee_perception dronebee_planning yaml-cpp)

add_subdirectory(sim)
