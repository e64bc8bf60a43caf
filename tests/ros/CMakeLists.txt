# ROS layer tests. Offline ones (bag round trip, CLI tools on bags, pressure, reindex, review,
# HTML in headless Chromium) need no master; test_ros_live_master gets its own roscore on a
# private port from a CTest fixture (label ros_master).
if(NOT TARGET dronebee_ros)
  # ROS 1 was not found: say so in the test list instead of silently having no ROS tests.
  add_test(NAME test_ros_node_pair COMMAND sh -c
           "echo 'SKIPPED: the ROS layer is not built (ROS 1 packages missing; see scripts/install_deps.sh)'; exit 77")
  set_tests_properties(test_ros_node_pair PROPERTIES LABELS "ros" SKIP_RETURN_CODE 77)
  return()
endif()
set(ROS_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/scratch)

add_executable(bag_crash_writer bag_crash_writer.cpp)
target_link_libraries(bag_crash_writer PRIVATE dronebee_ros dronebee_warnings)
target_compile_definitions(bag_crash_writer PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    DRONEBEE_ROS_TEST_DIR="${ROS_TEST_DIR}")

dronebee_gtest(test_ros
  SOURCES test_recorder.cpp test_review.cpp test_run_bag.cpp
  LIBS dronebee_ros
  LABELS ros)
target_compile_definitions(test_ros PRIVATE DRONEBEE_ROS_TEST_DIR="${ROS_TEST_DIR}"
                                            DRONEBEE_BAG_CRASH_WRITER="$<TARGET_FILE:bag_crash_writer>"
                                            DRONEBEE_CLI="$<TARGET_FILE:dronebee>")
add_dependencies(test_ros bag_crash_writer dronebee)

# Needs a master in main(): plain add_test, not gtest discovery (recipe gotcha 14).
add_executable(test_ros_live_master test_live_master.cpp)
target_link_libraries(test_ros_live_master PRIVATE dronebee_ros dronebee_msgs GTest::gtest dronebee_warnings)
target_include_directories(test_ros_live_master PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_ros_live_master PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                        DRONEBEE_ROS_TEST_DIR="${ROS_TEST_DIR}")

# dronebee_sim + dronebee_mission launched together over the fixture's master (roslaunch).
add_executable(test_ros_node_pair test_node_pair.cpp)
target_link_libraries(test_ros_node_pair PRIVATE dronebee_msgs dronebee_runtime_sim GTest::gtest dronebee_warnings)
target_include_directories(test_ros_node_pair PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_ros_node_pair PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      DRONEBEE_ROS_TEST_DIR="${ROS_TEST_DIR}")
add_dependencies(test_ros_node_pair dronebee_sim_node dronebee_mission_node)

string(MD5 _h "${CMAKE_BINARY_DIR}")
string(SUBSTRING "${_h}" 0 4 _h)
math(EXPR ROS_TEST_PORT "20000 + 0x${_h} % 20000")  # per-build-dir port: builds never share a master
set(ROS_TEST_ENV "ROS_MASTER_URI=http://localhost:${ROS_TEST_PORT}" "ROS_HOSTNAME=localhost"
    "ROS_HOME=${ROS_TEST_DIR}/ros_home" "ROS_LOG_DIR=${ROS_TEST_DIR}/ros_home/log"
    "ROS_PACKAGE_PATH=${DRONEBEE_DEVEL}/share" "PYTHONPATH=${DRONEBEE_DEVEL}/lib/python3/dist-packages"
    "CMAKE_PREFIX_PATH=${DRONEBEE_DEVEL}" "PATH=/usr/bin:$ENV{PATH}")
add_test(NAME ros_master_start COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/roscore_ctl.sh start)
add_test(NAME ros_master_stop COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/roscore_ctl.sh stop)
add_test(NAME test_ros_live_master COMMAND test_ros_live_master)
set_tests_properties(ros_master_start PROPERTIES FIXTURES_SETUP ros_master ENVIRONMENT "${ROS_TEST_ENV}"
                     LABELS "ros;ros_master" TIMEOUT 60)
set_tests_properties(ros_master_stop PROPERTIES FIXTURES_CLEANUP ros_master ENVIRONMENT "${ROS_TEST_ENV}"
                     LABELS "ros;ros_master" TIMEOUT 60)
set_tests_properties(test_ros_live_master PROPERTIES FIXTURES_REQUIRED ros_master ENVIRONMENT "${ROS_TEST_ENV}"
                     LABELS "ros;ros_master" TIMEOUT 120 RESOURCE_LOCK ros_master)
add_test(NAME test_ros_node_pair COMMAND test_ros_node_pair)
set_tests_properties(test_ros_node_pair PROPERTIES FIXTURES_REQUIRED ros_master ENVIRONMENT "${ROS_TEST_ENV}"
                     LABELS "ros;ros_master" TIMEOUT 300 RESOURCE_LOCK ros_master)
