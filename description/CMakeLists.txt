# The vehicle and sensor descriptions both sides read: the simulator builds its models from them,
# the onboard stack takes its jaw and camera geometry from them. Depends on services (camera
# intrinsics), config (the YAML reader) and Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
dronebee_library(dronebee_description
  SOURCES description_files.cpp
  PUBLIC_LIBS dronebee_services Eigen3::Eigen
  PRIVATE_LIBS dronebee_config)
