# Speed of the perception chain: detector, depth-to-3-D, both; run from the repo root.
if(TARGET dronebee_sim)
  add_executable(bench_perception bench_perception.cpp)
  target_link_libraries(bench_perception PRIVATE dronebee_perception dronebee_sim benchmark::benchmark
                        dronebee_warnings)
  target_include_directories(bench_perception PRIVATE ${PROJECT_SOURCE_DIR})
endif()
# The learned detector against the colour one on the same frames.
if(TARGET dronebee_sim)
  add_executable(bench_ffd bench_ffd.cpp)
  target_link_libraries(bench_ffd PRIVATE dronebee_perception dronebee_perception_ffd dronebee_sim
                        benchmark::benchmark dronebee_warnings)
  target_include_directories(bench_ffd PRIVATE ${PROJECT_SOURCE_DIR})
endif()
