# The simulator side of a mission: SimSide (the embedded simulator driven by one control period's
# commands, handing back the period's sensor samples and truth), SimMission = MissionCore + SimSide
# in lockstep, and the CSV telemetry of such a flight. The dronebee_sim ROS node is SimSide + topics.
dronebee_library(dronebee_runtime_sim
  SOURCES
    sim_setup.cpp
    sim_truth.cpp
    sim_side.cpp
    sim_mission.cpp
    telemetry_csv.cpp
  PUBLIC_LIBS dronebee_runtime dronebee_sim)
