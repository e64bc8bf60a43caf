find_package(tinyxml2 REQUIRED)
dronebee_library(dronebee_bt
  SOURCES
    clock.cpp
  PRIVATE_LIBS tinyxml2::tinyxml2)
