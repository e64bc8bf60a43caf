# Harvesting conditions, and the leaf support both leaf libraries share (service access with
# logging, registration, jaw geometry). Depends on bt_core and services only (ARCHITECTURE.md).
dronebee_library(dronebee_conditions
  SOURCES
    leaf_services.cpp
    jaw_alignment.cpp
    is_hover_stable.cpp
    has_target.cpp
    target_reached.cpp
    is_grasped.cpp
    battery_above.cpp
    kill_switch_released.cpp
    localization_healthy.cpp
    register_harvest_conditions.cpp
  PUBLIC_LIBS dronebee_bt dronebee_services)
