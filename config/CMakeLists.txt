# The one YAML reader every configuration loader uses (sections with bounds, dotted keys over
# defaults), and the ConfigError they throw. At the bottom with bt_core: std, yaml-cpp, Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
dronebee_library(dronebee_config
  SOURCES bounds.cpp suggest.cpp yaml_reader.cpp
  PUBLIC_LIBS Eigen3::Eigen yaml-cpp)
