# Speed of the EKF: IMU propagation, pose update, a late pose with its replay.
add_executable(bench_estimation bench_ekf.cpp)
target_link_libraries(bench_estimation PRIVATE dronebee_estimation benchmark::benchmark
                      dronebee_warnings)
target_include_directories(bench_estimation PRIVATE ${PROJECT_SOURCE_DIR})
