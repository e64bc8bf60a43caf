# Speed of the EKF: IMU propagation, pose update, a late pose with its replay.
add_executable(bench_estimation bench_ekf.cpp)
target_link_libraries(bench_estimation PRIVATE dronebee_estimation benchmark::benchmark
                      dronebee_warnings)
target_include_directories(bench_estimation PRIVATE ${PROJECT_SOURCE_DIR})

# The SLAM front end and stereo matching against cv::ORB (a plain program: medians, p95 and
# quality figures; see the file's header).
if(TARGET dronebee_slam)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
  add_executable(bench_slam_front_end bench_slam_front_end.cpp)
  target_link_libraries(bench_slam_front_end PRIVATE dronebee_slam ${OpenCV_LIBS} dronebee_warnings)
  target_include_directories(bench_slam_front_end PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(bench_slam_front_end PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
