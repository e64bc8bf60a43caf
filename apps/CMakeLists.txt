# The `dronebee` CLI on CLI11: main.cpp builds the command tree; every subcommand is one file under
# commands/ that registers itself and declares its options. Each component's commands link the
# component's library if it is built.
find_package(CLI11 CONFIG REQUIRED)  # Debian: libcli11-dev (header-only)
file(GLOB DRONEBEE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(dronebee main.cpp cli_common.cpp command_registry.cpp config_lookup.cpp harvest_trials.cpp
                        option_checks.cpp tree_session.cpp ${DRONEBEE_COMMAND_SOURCES})
target_include_directories(dronebee PRIVATE ${PROJECT_SOURCE_DIR})
# The source tree is where configs and trees are found last (runtime/data_files.hpp).
target_compile_definitions(dronebee PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dronebee PRIVATE CLI11::CLI11 dronebee_warnings)
foreach(lib dronebee_bt dronebee_slam dronebee_sim dronebee_control dronebee_estimation dronebee_perception
            dronebee_actions dronebee_conditions dronebee_ros dronebee_ros_sim_telemetry dronebee_runtime
            dronebee_runtime_sim dronebee_experiments)
  if(TARGET ${lib})
    target_link_libraries(dronebee PRIVATE ${lib})
  endif()
endforeach()
set_target_properties(dronebee PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
