find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# State estimation. One list per piece, so the SLAM and the fruit instance map add their own
# files (and dependencies) without touching the EKF's.
set(DRONEBEE_ESTIMATION_EKF_SOURCES
  imu_propagation.cpp
  pose_update.cpp
  error_state_ekf.cpp
  ekf_config.cpp
  ekf_localization.cpp)

# The fruit instance map: instances, OctoMap occupancy of the rig, target policies.
find_package(octomap REQUIRED)
set(DRONEBEE_ESTIMATION_FRUIT_MAP_SOURCES
  fruit_instance_map.cpp
  fruit_map_io.cpp
  fruit_map_service.cpp
  rig_occupancy.cpp
  target_selection.cpp)

dronebee_library(dronebee_estimation
  SOURCES
    ${DRONEBEE_ESTIMATION_EKF_SOURCES}
    ${DRONEBEE_ESTIMATION_FRUIT_MAP_SOURCES}
  PUBLIC_LIBS dronebee_services Eigen3::Eigen
  PRIVATE_LIBS dronebee_config yaml-cpp ${OCTOMAP_LIBRARIES})
# OctoMap's headers stay private: only rig_occupancy.cpp includes them.
target_include_directories(dronebee_estimation SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})

# The stereo visual SLAM is a library of its own (OpenCV), so the EKF and the fruit map build
# without it.
add_subdirectory(slam)
