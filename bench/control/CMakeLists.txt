# Speed of the controller step and of the thrust laws (Google Benchmark). The control
# experiments behind `dronebee experiment control` live in experiments/ (dronebee_experiments).
add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE dronebee_control benchmark::benchmark dronebee_warnings)
target_include_directories(bench_control PRIVATE ${PROJECT_SOURCE_DIR})
