# dronebee_experiments: the closed-loop experiments behind `dronebee experiment ...` (issue 4's
# control experiments: hover, force pulses, grasp, per-axis servoing), run in the simulator with
# the EKF in the loop. A library, not a benchmark, so the CLI has them in every build that has
# the simulator, whether or not the Google Benchmark programs are built.
if(TARGET dronebee_sim AND TARGET dronebee_control AND TARGET dronebee_estimation)
  dronebee_library(dronebee_experiments
    SOURCES
      closed_loop.cpp
      control_experiments.cpp
      experiment_report.cpp
      svg_plot.cpp
    PUBLIC_LIBS dronebee_control dronebee_estimation dronebee_sim)
  # Whoever links the library (the CLI's experiment commands) knows it has the experiments.
  target_compile_definitions(dronebee_experiments INTERFACE DRONEBEE_HAVE_CONTROL_EXPERIMENTS=1)
endif()
