# The detector's training code is Python (Debian's python3-torch); its tests run under the same
# interpreter that trains, as one ctest entry.
find_program(DRONEBEE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME test_ffd_training
         COMMAND ${DRONEBEE_PYTHON3} -m unittest -v test_ffd_training
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
