# Harvesting conditions, one node per file pair. Depends on bt_core, services and leaf_support.
dronebee_library(dronebee_conditions
  SOURCES
    is_hover_stable.cpp
    has_target.cpp
    target_reached.cpp
    is_grasped.cpp
    battery_above.cpp
    kill_switch_released.cpp
    localization_healthy.cpp
    register_harvest_conditions.cpp
  PUBLIC_LIBS dronebee_bt dronebee_services dronebee_leaf_support)
