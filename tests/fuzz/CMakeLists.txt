# Corpus-driven fuzzing of the XML loader and the script parser, run by ctest on any compiler.
add_library(dronebee_fuzz_targets STATIC fuzz_targets.cpp)
target_include_directories(dronebee_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dronebee_fuzz_targets PUBLIC dronebee_bt PRIVATE dronebee_warnings)

dronebee_gtest(test_fuzz_corpus SOURCES test_fuzz_corpus.cpp LIBS dronebee_fuzz_targets LABELS fuzz)

# Coverage-guided fuzzing with libFuzzer: cmake -DDRONEBEE_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
#   build/tests/fuzz/fuzz_tree_xml tests/fuzz/corpus/xml -max_total_time=60
# (scripts/fuzz.sh does that for every target, on a copy of its corpus; fuzz_script and
# fuzz_script_eval share corpus/script)
if(DRONEBEE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DRONEBEE_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  foreach(target tree_xml script script_eval)
    set(src libfuzzer_xml.cpp)
    if(target STREQUAL "script")
      set(src libfuzzer_script.cpp)
    elseif(target STREQUAL "script_eval")
      set(src libfuzzer_script_eval.cpp)
    endif()
    add_executable(fuzz_${target} ${src})
    target_link_libraries(fuzz_${target} PRIVATE dronebee_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
