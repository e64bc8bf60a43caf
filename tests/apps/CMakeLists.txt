# The `dronebee` command line, run as a user would. Each test checks the exit code and the text.
set(DB $<TARGET_FILE:dronebee>)
set(SRC ${PROJECT_SOURCE_DIR})

add_test(NAME cli_tree_validate_harvest COMMAND ${DB} tree validate ${SRC}/trees/harvest.xml)
set_tests_properties(cli_tree_validate_harvest PROPERTIES PASS_REGULAR_EXPRESSION "harvest.xml: OK")

add_test(NAME cli_tree_validate_reports_file_and_line COMMAND ${DB} tree validate ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_port.xml)
set_tests_properties(cli_tree_validate_reports_file_and_line PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_port.xml:5: error: Sleep has no port 'msecs' \\(did you mean 'msec'\\?\\)")
add_test(NAME cli_tree_validate_exit_code COMMAND ${DB} tree validate ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_port.xml)
set_tests_properties(cli_tree_validate_exit_code PROPERTIES WILL_FAIL TRUE)

add_test(NAME cli_tree_run_nominal_mission COMMAND ${DB} tree run ${SRC}/trees/harvest.xml --mocks ${SRC}/trees/mocks/nominal.json --quiet)
set_tests_properties(cli_tree_run_nominal_mission PROPERTIES PASS_REGULAR_EXPRESSION "result: SUCCESS after [0-9]+ ticks")

add_test(NAME cli_tree_run_failure_exits_1 COMMAND ${CMAKE_COMMAND} -DCMD=${DB}
  "-DARGS=tree;run;${CMAKE_CURRENT_SOURCE_DIR}/data/sleepy.xml;--tick-period-ms;50" -DEXPECT=1
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_tree_run_max_ticks_exits_2 COMMAND ${CMAKE_COMMAND} -DCMD=${DB}
  "-DARGS=tree;run;${CMAKE_CURRENT_SOURCE_DIR}/data/sleepy.xml;--max-ticks;2" -DEXPECT=2
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_tree_run_unmocked_leaf_exits_2 COMMAND ${CMAKE_COMMAND} -DCMD=${DB}
  "-DARGS=tree;run;${SRC}/trees/harvest.xml" -DEXPECT=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

add_test(NAME cli_tree_run_writes_jsonl_trace COMMAND ${CMAKE_COMMAND} -DCMD=${DB}
  "-DARGS=tree;run;${SRC}/trees/harvest.xml;--mocks;${SRC}/trees/mocks/grasp_fails.json;--quiet;--trace;${CMAKE_CURRENT_BINARY_DIR}/trace.jsonl"
  -DEXPECT=0 -DTRACE=${CMAKE_CURRENT_BINARY_DIR}/trace.jsonl -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

add_test(NAME cli_tree_models_for_groot COMMAND ${DB} tree models ${SRC}/trees/harvest_nodes.xml)
set_tests_properties(cli_tree_models_for_groot PROPERTIES
  PASS_REGULAR_EXPRESSION "<Action ID=\"VisualServo\"[^>]*>.*<input_port name=\"approach_speed\" type=\"double\" default=\"0.15\">")

add_test(NAME cli_tree_print COMMAND ${DB} tree print ${SRC}/trees/harvest.xml)
set_tests_properties(cli_tree_print PROPERTIES PASS_REGULAR_EXPRESSION "SubTree ID|PickFruit \"pick\" target={target}")

# An output that cannot be written fails before the flight, not after it (nothing flown is lost).
add_test(NAME cli_run_unwritable_json_fails_before_flying
         COMMAND ${DB} run --config ${SRC}/configs/missions/harvest_sim.yaml --quiet --json ${CMAKE_CURRENT_BINARY_DIR}/no/such/dir/m.json)
set_tests_properties(cli_run_unwritable_json_fails_before_flying PROPERTIES
  PASS_REGULAR_EXPRESSION "cannot write .*m.json" FAIL_REGULAR_EXPRESSION "Harvest summary")
