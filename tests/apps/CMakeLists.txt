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

# A tree that began the rig search and succeeded without flying it: not a success.
add_test(NAME cli_run_unfinished_search_exits_1 COMMAND ${CMAKE_COMMAND} -DCMD=${DB}
  "-DARGS=run;--tree;${CMAKE_CURRENT_SOURCE_DIR}/data/unfinished_search.xml;--quiet" -DEXPECT=1
  "-DMATCH=rig +not searched.*the mission ended before the rig search did"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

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

# ---- The parser: help, usage errors, checks (fast: nothing is flown) -------------------------
# cli_expect(NAME EXIT CODES... [MATCH REGEX] [NOMATCH REGEX] ARGS ARGS...): dronebee ARGS exits
# with one of CODES, and its output matches MATCH and not NOMATCH.
function(cli_expect name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "MATCH;NOMATCH" "EXIT;ARGS")
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DCMD=${DB} "-DARGS=${T_ARGS}" "-DEXPECT=${T_EXIT}"
           "-DMATCH=${T_MATCH}" "-DNOMATCH=${T_NOMATCH}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()

# Every command and group answers --help (and -h) with its options and their defaults, exit 0.
cli_expect(cli_help EXIT 0 ARGS --help
  MATCH "Usage: dronebee.*run.*DRONEBEE_CONFIG_DIR.*Exit codes:.*2  usage or configuration error")
cli_expect(cli_help_short EXIT 0 ARGS -h MATCH "Subcommands:.*experiment.*sim.*tree")
cli_expect(cli_help_word EXIT 0 ARGS help run MATCH "Usage: dronebee run")
cli_expect(cli_help_run EXIT 0 ARGS run --help
  MATCH "--config TEXT=configs/missions/harvest_sim.yaml.*--seed UINT:>= 0.*--telemetry-period FLOAT:> 0=0.1")
cli_expect(cli_help_run_short EXIT 0 ARGS run -h MATCH "--time-limit FLOAT:> 0")
cli_expect(cli_help_sim EXIT 0 ARGS sim --help MATCH "Usage: dronebee sim.*record.*render")
cli_expect(cli_help_sim_record EXIT 0 ARGS sim record --help
  MATCH "Usage: dronebee sim record.*--world TEXT=nominal.*--out TEXT REQUIRED.*--trajectory TEXT=survey")
cli_expect(cli_help_sim_render EXIT 0 ARGS sim render -h MATCH "--views INT:>= 1=3")
cli_expect(cli_help_tree_validate EXIT 0 ARGS tree validate --help MATCH "Usage: dronebee tree validate.*FILE.*--quiet")
cli_expect(cli_help_tree_run EXIT 0 ARGS tree run --help MATCH "--tick-period-ms FLOAT:> 0=20.*--max-ticks INT:>= 1=100000")
cli_expect(cli_help_experiment_harvest EXIT 0 ARGS experiment harvest --help
  MATCH "--missions INT:>= 1=100.*--seed-base UINT:>= 0=1.*--shard TEXT:I/N.*--resume.*--jobs.*--shape TEXT:sine\\|steps=sine")
cli_expect(cli_help_experiment_merge EXIT 0 ARGS experiment merge --help MATCH "PARTS.*--json.*--campaign")
cli_expect(cli_help_experiment_control EXIT 0 ARGS experiment control --help MATCH "--pulse-seconds FLOAT:>= 100=120")
cli_expect(cli_help_experiment_perception EXIT 0 ARGS experiment perception --help MATCH "--pose TEXT:sensor\\|truth=sensor")
cli_expect(cli_help_detect EXIT 0 ARGS detect --help
  MATCH "Usage: dronebee detect.*--images TEXT REQUIRED.*--coco.*--model TEXT=ffd.*--threshold FLOAT:in \\[0, 1\\].*--out TEXT REQUIRED.*--show.*exit code is 1")

# Nothing to run: the list of what there is, on stderr, exit 2.
cli_expect(cli_no_command EXIT 2 ARGS "" MATCH "Subcommands:")
cli_expect(cli_group_lists_its_commands EXIT 2 ARGS sim MATCH "Usage: dronebee sim.*record.*render")
cli_expect(cli_experiment_group_lists_its_commands EXIT 2 ARGS experiment MATCH "harvest.*merge")

# A mistyped option or command is named with the nearest valid one.
cli_expect(cli_unknown_option_suggests EXIT 2 ARGS run --sed 3
  MATCH "dronebee run: unknown option --sed; did you mean --seed\\?")
cli_expect(cli_unknown_option_with_value_suggests EXIT 2 ARGS sim record --trajectroy=hover --out x
  MATCH "unknown option --trajectroy; did you mean --trajectory\\?")
# ... and first, when it also leaves a required option missing.
cli_expect(cli_unknown_option_before_missing_one EXIT 2 ARGS sim render --ot x MATCH "unknown option --ot; did you mean --out\\?")
cli_expect(cli_unknown_command_suggests EXIT 2 ARGS rnu MATCH "unknown command 'rnu'; did you mean 'run'\\?")
cli_expect(cli_unexpected_argument EXIT 2 ARGS run extra MATCH "dronebee run: unexpected argument 'extra'")
# A word after a command is never taken for another command.
cli_expect(cli_no_second_command EXIT 1 ARGS tree print run MATCH "run: no such file")

# Values are checked where the option is declared, before anything is loaded or flown.
cli_expect(cli_check_missions EXIT 2 ARGS experiment harvest --campaign --missions 0
  MATCH "--missions: must be >= 1, got 0")
cli_expect(cli_check_battery EXIT 2 ARGS run --battery 1.5 MATCH "--battery: must be in \\[0, 1\\], got 1.5")
cli_expect(cli_check_seed EXIT 2 ARGS run --seed x MATCH "--seed: must be a whole number >= 0, got 'x'")
cli_expect(cli_check_time_limit EXIT 2 ARGS run --time-limit 0 MATCH "--time-limit: must be > 0")
cli_expect(cli_check_jobs EXIT 2 ARGS experiment harvest --jobs 0 MATCH "--jobs: must be >= 1")
cli_expect(cli_check_tick_period EXIT 2 ARGS tree run x.xml --tick-period-ms -1 MATCH "--tick-period-ms: must be > 0")
cli_expect(cli_check_shape EXIT 2 ARGS experiment harvest --servo --shape square MATCH "--shape: must be one of sine\\|steps")
cli_expect(cli_check_shard EXIT 2 ARGS experiment harvest --shard 3/2 MATCH "--shard: must be I/N")
cli_expect(cli_seed_base_needs_campaign EXIT 2 ARGS experiment harvest --seed-base 101 MATCH "--seed-base requires --campaign")
cli_expect(cli_resume_needs_jsonl EXIT 2 ARGS experiment harvest --resume MATCH "--resume requires --jsonl")
cli_expect(cli_experiments_list_checked EXIT 2 ARGS experiment control --experiments hover,hovr
  MATCH "--experiments: must be one of hover\\|pulses")
# detect: what it reads is checked first, and the detector named before any photo is read.
set(NOIMAGES ${SRC}/tests/data/coco)  # a folder without photos
set(DETECT_OUT ${CMAKE_CURRENT_BINARY_DIR}/detect.json)
cli_expect(cli_detect_needs_images EXIT 2 ARGS detect --out ${DETECT_OUT} MATCH "--images is required")
cli_expect(cli_detect_no_images_folder EXIT 2 ARGS detect --images /nonexistent-dronebee-dir --out ${DETECT_OUT}
  MATCH "--images: no folder /nonexistent-dronebee-dir")
cli_expect(cli_detect_folder_without_photos EXIT 2 ARGS detect --images ${NOIMAGES} --model color --out ${DETECT_OUT}
  MATCH "--images .*/tests/data/coco: no .jpg, .jpeg or .png files")
cli_expect(cli_detect_threshold_checked EXIT 2 ARGS detect --images ${NOIMAGES} --out ${DETECT_OUT} --threshold 2
  MATCH "--threshold: must be in \\[0, 1\\], got 2")
cli_expect(cli_detect_unknown_model EXIT 2 ARGS detect --images ${NOIMAGES} --out ${DETECT_OUT} --model colour
  MATCH "--model 'colour': neither a detector of this build \\(color.*\\) nor a TorchScript model file \\(.pt\\)")
cli_expect(cli_detect_model_file_missing EXIT 2 ARGS detect --images ${NOIMAGES} --out ${DETECT_OUT}
  --model /nonexistent-dronebee-dir/m.pt MATCH "--model /nonexistent-dronebee-dir/m.pt: no such file")
# The committed FFD model on the committed simulator frame, through the command as a user runs it:
# apples found, and the fixture's JSON beside the frame left out as not an image.
cli_expect(cli_detect_committed_ffd_model EXIT 0
  ARGS detect --images ${SRC}/tests/data/ffd --model ffd --out ${CMAKE_CURRENT_BINARY_DIR}/ffd_committed_pred.json
  MATCH "1 other file.*left out.*[1-9][0-9]* apples in 1 images")
cli_expect(cli_detect_size_needs_ffd EXIT 2 ARGS detect --images ${NOIMAGES} --out ${DETECT_OUT} --model color --size 320
  MATCH "--size: the color detector takes no input size")
cli_expect(cli_detect_coco_missing EXIT 2 ARGS detect --images ${NOIMAGES} --out ${DETECT_OUT} --coco /nonexistent-dronebee-dir/gt.json
  MATCH "--coco: no such file /nonexistent-dronebee-dir/gt.json")
cli_expect(cli_detect_coco_not_instances EXIT 2 ARGS detect --images ${NOIMAGES} --out ${DETECT_OUT} --model color
  --coco ${SRC}/tests/data/coco/boxes_pred_none.json MATCH "--coco: .*boxes_pred_none.json: expected a COCO instances object")

# Every output path is checked when the line is parsed (its folder exists and is writable), so a
# bad one fails at once, exit 2, naming the option: nothing is flown or computed first.
set(NODIR /nonexistent-dronebee-dir)
foreach(spec
    "run_bag|run;--bag;${NODIR}/x.bag|--bag"
    "run_json|run;--json;${NODIR}/x.json|--json"
    "run_trace|run;--trace;${NODIR}/x.jsonl|--trace"
    "run_telemetry|run;--telemetry;${NODIR}/x.csv|--telemetry"
    "run_json_is_a_folder|run;--json;${CMAKE_CURRENT_SOURCE_DIR}/data|--json"
    "harvest_jsonl|experiment;harvest;--jsonl;${NODIR}/x.jsonl|--jsonl"
    "harvest_json|experiment;harvest;--json;${NODIR}/x.json|--json"
    "harvest_csv|experiment;harvest;--servo;--csv;${NODIR}/x.csv|--csv"
    "merge_json|experiment;merge;${NODIR}/p.jsonl;--json;${NODIR}/x.json|--json"
    "perception_json|experiment;perception;--json;${NODIR}/x.json|--json"
    "control_json|experiment;control;--json;${NODIR}/x.json|--json"
    "control_out|experiment;control;--out;${SRC}/CMakeLists.txt/out|--out"
    "sim_render_out|sim;render;--out;${SRC}/CMakeLists.txt|--out"
    "tree_run_trace|tree;run;${SRC}/trees/harvest.xml;--trace;${NODIR}/x.jsonl|--trace"
    "detect_out|detect;--images;${SRC}/tests/data/coco;--out;${NODIR}/x.json|--out"
    "detect_show|detect;--images;${SRC}/tests/data/coco;--out;${CMAKE_CURRENT_BINARY_DIR}/x.json;--show;${SRC}/CMakeLists.txt|--show")
  string(REPLACE "|" ";" parts "${spec}")
  list(GET parts 0 name)
  list(GET parts -1 option)
  list(REMOVE_AT parts 0 -1)
  cli_expect(cli_output_checked_first_${name} EXIT 2 MATCH "${option}: cannot write" NOMATCH "Harvest summary|result:"
             ARGS ${parts})
endforeach()

# The options that override a mission key take the key's bounds (runtime::mission_bounds), NaN
# and infinities never.
cli_expect(cli_check_kill_switch_nan EXIT 2 ARGS run --kill-switch-at nan
  MATCH "--kill-switch-at: must be a number -1 \\(never\\) or >= 0, got 'nan'")
cli_expect(cli_check_kill_switch_negative EXIT 2 ARGS run --kill-switch-at -0.5
  MATCH "--kill-switch-at: must be -1 \\(never\\) or >= 0, got -0.5")
cli_expect(cli_check_battery_nan EXIT 2 ARGS run --battery nan MATCH "--battery: must be a number in \\[0, 1\\], got 'nan'")
cli_expect(cli_check_battery_negative EXIT 2 ARGS run --battery -0.5 MATCH "--battery: must be in \\[0, 1\\], got -0.5")
cli_expect(cli_check_battery_above_one EXIT 2 ARGS run --battery 2 MATCH "--battery: must be in \\[0, 1\\], got 2")
cli_expect(cli_check_time_limit_inf EXIT 2 ARGS run --time-limit inf MATCH "--time-limit: must be a number > 0, got 'inf'")
cli_expect(cli_check_time_limit_negative EXIT 2 ARGS run --time-limit -3 MATCH "--time-limit: must be > 0, got -3")
cli_expect(cli_check_apples_negative EXIT 2 ARGS run --apples -1 MATCH "--apples: must be a whole number in \\[0, 1000\\], got -1")
cli_expect(cli_check_seed_negative EXIT 2 ARGS run --seed -1 MATCH "--seed: must be a whole number >= 0, got -1")
cli_expect(cli_check_skew EXIT 2 ARGS sim record --out x --skew 2 MATCH "--skew: must be in \\[-1, 1\\], got 2")
# Apples that do not fit are an error naming what asked for them and how many fit.
cli_expect(cli_apples_that_do_not_fit EXIT 2 ARGS run --apples 1000 --quiet
  MATCH "--apples: 1000 apples asked for, only [0-9]+ fit on the rig" NOMATCH "Harvest summary")
cli_expect(cli_world_apples_that_do_not_fit EXIT 2 ARGS run --world ${CMAKE_CURRENT_SOURCE_DIR}/data/apart_world.yaml --quiet
  MATCH "apart_world.yaml: apples.count: 12 apples asked for, only 1 fit on the rig" NOMATCH "Harvest summary")
# A config's unknown key: file, line, key and the nearest valid one.
cli_expect(cli_config_unknown_key EXIT 2 ARGS run --config ${CMAKE_CURRENT_SOURCE_DIR}/data/misspelt_mission.yaml
  MATCH "misspelt_mission.yaml:10: seeed: unknown key; did you mean 'seed'\\?" NOMATCH "Harvest summary")

# ---- Files found wherever the user stands ------------------------------------------------------
# cli_elsewhere(NAME EXIT CODES... [MATCH R] [NOMATCH R] [CONFIG_SEED N] ARGS ARGS...): as
# cli_expect, run from a fresh folder outside the repository (run_elsewhere.cmake).
function(cli_elsewhere name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "MATCH;NOMATCH;CONFIG_SEED" "EXIT;ARGS")
  set(seed "")
  if(DEFINED T_CONFIG_SEED)
    set(seed -DCONFIG_SEED=${T_CONFIG_SEED})
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DCMD=${DB} -DSRC=${SRC} "-DARGS=${T_ARGS}" "-DEXPECT=${T_EXIT}"
           "-DMATCH=${T_MATCH}" "-DNOMATCH=${T_NOMATCH}" ${seed} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_elsewhere.cmake)
endfunction()

# The default --config and everything the mission YAML names come from the source tree: the
# mission flies (FAILURE or time limit are fine; a configuration error, 2, is not).
cli_elsewhere(cli_run_outside_the_repository EXIT 0 1 ARGS run --seed 2 --quiet --time-limit 5
  MATCH "mission: .*configs/missions/harvest_sim.yaml.*seed: 2.*Harvest summary")
cli_elsewhere(cli_run_world_by_name_outside EXIT 0 1 ARGS run --world crowded --quiet --time-limit 1
  MATCH "world: [^ ]*configs/worlds/crowded.yaml")
# $DRONEBEE_CONFIG_DIR comes before the source tree.
cli_elsewhere(cli_config_dir_honoured EXIT 0 1 CONFIG_SEED 77 ARGS run --quiet --time-limit 1
  MATCH "mission: [^ ]*/data/configs/missions/harvest_sim.yaml .*seed: 77")
# A file found nowhere: where it was looked for.
cli_elsewhere(cli_config_not_found_says_where EXIT 2 ARGS run --config configs/missions/nope.yaml
  MATCH "configs/missions/nope.yaml: no such file; looked in configs/missions/nope.yaml \\(the working directory, .*\\), .*/configs/missions/nope.yaml \\(the source tree\\)")
cli_elsewhere(cli_tree_validate_outside EXIT 0 ARGS tree validate trees/harvest.xml MATCH "harvest.xml: OK")

# ---- Campaigns in shards, resumed, merged (5 short missions, flown four times) ------------------
add_test(NAME cli_experiment_shards_resume_merge
         COMMAND ${CMAKE_COMMAND} -DCMD=${DB} -DSRC=${SRC} -P ${CMAKE_CURRENT_SOURCE_DIR}/shards.cmake)

# `dronebee slam`: eval scores a known offset as no error, counts the lost frames, and refuses
# bad input with exit 2; run refuses a folder that is not a dataset.
cli_expect(cli_slam_help EXIT 0 ARGS slam --help MATCH "Usage: dronebee slam.*eval.*run")
cli_expect(cli_slam_eval_offset EXIT 0
  ARGS slam eval --est ${CMAKE_CURRENT_SOURCE_DIR}/data/slam_traj_b.txt --gt ${CMAKE_CURRENT_SOURCE_DIR}/data/slam_traj_a.txt
  MATCH "ate_rmse_m=0.0000 .*matched=5 of 5 lost=1")
cli_expect(cli_slam_eval_bad_format EXIT 2
  ARGS slam eval --est ${CMAKE_CURRENT_SOURCE_DIR}/data/slam_traj_b.txt --gt ${CMAKE_CURRENT_SOURCE_DIR}/data/slam_traj_a.txt --gt-format bag
  MATCH "--gt-format")
cli_expect(cli_slam_eval_not_a_trajectory EXIT 2
  ARGS slam eval --est ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_port.xml --gt ${CMAKE_CURRENT_SOURCE_DIR}/data/slam_traj_a.txt
  MATCH "bad_port.xml:1: ")
cli_expect(cli_slam_run_not_a_dataset EXIT 2 ARGS slam run --dataset ${CMAKE_CURRENT_SOURCE_DIR}/data
  MATCH "--dataset: .*no mav0/cam0")

get_property(cli_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${cli_tests} PROPERTIES LABELS cli)

# `dronebee detect` on a folder of synthetic photos made by the test (OpenCV), its results read
# back with the project's COCO reader: the binary is run as a user would.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
dronebee_gtest(test_detect_command SOURCES test_detect_command.cpp LIBS dronebee_experiments ${OpenCV_LIBS} LABELS cli)
target_compile_definitions(test_detect_command PRIVATE DRONEBEE_CLI="$<TARGET_FILE:dronebee>")
add_dependencies(test_detect_command dronebee)
