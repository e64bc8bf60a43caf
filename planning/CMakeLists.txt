# Where to look from: which part of the rig the camera has seen and the next-best viewpoint
# (services::RigSearch). Eigen only.
dronebee_library(dronebee_planning
  SOURCES
    view_model.cpp
    rig_coverage.cpp
    rig_search_planner.cpp
  PUBLIC_LIBS dronebee_services)
