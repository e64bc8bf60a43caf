# Shared target settings: warnings, include root, test registration.

add_library(dronebee_warnings INTERFACE)
target_compile_options(dronebee_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual)
if(DRONEBEE_WERROR)
  # maybe-uninitialized stays a warning: GCC 12 reports it inside Eigen's fixed-size expressions at
  # -O2 (Eigen/src/Core/functors/BinaryFunctors.h) where every coefficient is written first.
  target_compile_options(dronebee_warnings INTERFACE -Werror -Wno-error=maybe-uninitialized)
endif()

# dronebee_library(NAME SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# Includes are rooted at the repository: #include "bt_core/tree.hpp".
function(dronebee_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS} dronebee_warnings)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# dronebee_gtest(NAME SOURCES ... LIBS ... [LABELS ...])
# Discovery runs at test time (PRE_TEST) so that building never executes a test binary.
function(dronebee_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main dronebee_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DRONEBEE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  include(GoogleTest)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${ARG_LABELS}")
endfunction()
