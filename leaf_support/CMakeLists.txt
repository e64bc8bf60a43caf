# What every harvesting leaf shares, as Nav2 keeps its BT node bases beside the plugins: the
# services a leaf may call, logged (logged_services), the base of the synchronous leaves
# (sync_service_leaf), registration with ports and needed services (leaf_registration), and the
# jaw geometry leaves reason with (jaw_alignment). actions/ and conditions/ both depend on it,
# never on each other. Depends on bt_core and services only.
dronebee_library(dronebee_leaf_support
  SOURCES
    logged_services.cpp
    jaw_alignment.cpp
  PUBLIC_LIBS dronebee_bt dronebee_services)
