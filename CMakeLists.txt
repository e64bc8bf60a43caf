cmake_minimum_required(VERSION 3.16)
project(dronebee VERSION 0.1.0 LANGUAGES CXX)

# ---- Build defaults -------------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Debian's ROS CMake code runs python helpers that only Debian's interpreter can import
# (a pyenv python3 may come first on PATH): force it before any find_package.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Debian python3 (ROS modules)")
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Debian python3 (catkin)")

option(DRONEBEE_BUILD_TESTS "Build the unit, conformance and integration tests" ON)
option(DRONEBEE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(DRONEBEE_WITH_ROS "Build the ROS 1 layer (ros/) and its tests" ON)
option(DRONEBEE_WERROR "Treat compiler warnings as errors (CI turns it on)" OFF)

# Sanitizers for the whole build: "address,undefined" or "thread" (scripts/sanitize.sh uses a
# build folder of its own for each).
set(DRONEBEE_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined | thread | empty")
if(DRONEBEE_SANITIZE)
  add_compile_options(-fsanitize=${DRONEBEE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${DRONEBEE_SANITIZE})
endif()

# Coverage-guided fuzzing (tests/fuzz): every target is instrumented, the drivers link libFuzzer.
option(DRONEBEE_FUZZ "Build libFuzzer targets (clang and libclang-rt-dev; instruments everything)" OFF)
if(DRONEBEE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DronebeeTargets)

# ---- One folder, one library (see ARCHITECTURE.md); order follows the dependency arrows ------
foreach(component bt_core config services description control estimation sim perception planning leaf_support conditions actions runtime experiments ros apps)
  if(component STREQUAL "ros" AND NOT DRONEBEE_WITH_ROS)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

if(DRONEBEE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DRONEBEE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
