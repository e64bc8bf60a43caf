# Speed of the controller step, and the control experiments (issue 4) behind
# `dronebee experiment control`; the experiments need the simulator.
add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE dronebee_control benchmark::benchmark dronebee_warnings)
target_include_directories(bench_control PRIVATE ${PROJECT_SOURCE_DIR})

if(TARGET dronebee_sim)
  dronebee_library(dronebee_control_experiments
    SOURCES
      closed_loop.cpp
      control_experiments.cpp
      experiment_report.cpp
      svg_plot.cpp
    PUBLIC_LIBS dronebee_control dronebee_estimation dronebee_sim)
  # The CLI's command file (apps/commands/experiment_control.cpp) calls into this library.
  if(TARGET dronebee)
    target_link_libraries(dronebee PRIVATE dronebee_control_experiments)
    target_compile_definitions(dronebee PRIVATE DRONEBEE_HAVE_CONTROL_EXPERIMENTS=1)
  endif()
endif()
