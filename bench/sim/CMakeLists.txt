# Simulated seconds per wall second (reported as the "sim_rate" counter; median over repetitions).
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE dronebee_sim benchmark::benchmark_main dronebee_warnings)
target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_sim PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Deterministic renderer workload for callgrind, and frame checksums/dumps (see the file's header).
add_executable(render_profile render_profile.cpp)
target_link_libraries(render_profile PRIVATE dronebee_sim dronebee_warnings)
target_include_directories(render_profile PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(render_profile PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
