# Logging overhead: ticks/s of the mocked harvest mission with no logger, with the recorder
# (queue + writer thread, no sink), and with the recorder writing a bag; medians and ratios.
if(NOT TARGET dronebee_ros)
  return()
endif()
add_executable(bench_ros_logging bench_ros_logging.cpp)
target_link_libraries(bench_ros_logging PRIVATE dronebee_ros dronebee_warnings)
target_include_directories(bench_ros_logging PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_ros_logging PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     DRONEBEE_ROS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")

# Overhead of `dronebee run --bag` on a simulated one-apple mission (medians, ratio to no recorder).
add_executable(bench_ros_mission bench_ros_mission.cpp)
target_link_libraries(bench_ros_mission PRIVATE dronebee_ros_sim_telemetry dronebee_runtime_sim dronebee_warnings)
target_include_directories(bench_ros_mission PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_ros_mission PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     DRONEBEE_ROS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
