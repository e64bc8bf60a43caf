find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# State estimation. One list per piece, so the SLAM and the fruit instance map add their own
# files (and dependencies) without touching the EKF's.
set(DRONEBEE_ESTIMATION_EKF_SOURCES
  imu_propagation.cpp
  pose_update.cpp
  error_state_ekf.cpp
  ekf_config.cpp)

dronebee_library(dronebee_estimation
  SOURCES
    ${DRONEBEE_ESTIMATION_EKF_SOURCES}
  PUBLIC_LIBS dronebee_services Eigen3::Eigen
  PRIVATE_LIBS yaml-cpp)
