# The `dronebee` CLI: main.cpp dispatches; every subcommand is one file under commands/ that
# registers itself. Each component's commands link the component's library if it is built.
file(GLOB DRONEBEE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(dronebee main.cpp cli_args.cpp command_registry.cpp tree_session.cpp ${DRONEBEE_COMMAND_SOURCES})
target_include_directories(dronebee PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dronebee PRIVATE dronebee_warnings)
foreach(lib dronebee_bt dronebee_sim dronebee_control dronebee_estimation dronebee_perception
            dronebee_actions dronebee_conditions dronebee_ros dronebee_runtime dronebee_experiments)
  if(TARGET ${lib})
    target_link_libraries(dronebee PRIVATE ${lib})
  endif()
endforeach()
set_target_properties(dronebee PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
