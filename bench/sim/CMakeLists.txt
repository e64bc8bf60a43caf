# Simulated seconds per wall second (reported as the "sim_rate" counter; median over repetitions).
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE dronebee_sim benchmark::benchmark_main dronebee_warnings)
target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_sim PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
