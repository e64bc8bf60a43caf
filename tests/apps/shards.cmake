# `experiment harvest --shard` and `--resume`, and `experiment merge`, end to end: the paper's
# experiments at one trial each (5 missions) on a mission stopped after 1 s, flown whole, in two
# shards, and shard 1 again after its file was cut mid-line: the merged parts (given in either
# order) summarise as the whole run does, to the byte but for the wall-clock times.
cmake_minimum_required(VERSION 3.16)  # IN_LIST, in script mode too
execute_process(COMMAND mktemp -d /tmp/dronebee-shards-XXXXXX OUTPUT_VARIABLE tmp OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT IS_DIRECTORY "${tmp}")
  message(FATAL_ERROR "cannot make a temporary folder")
endif()
unset(ENV{DRONEBEE_CONFIG_DIR})
file(READ "${SRC}/configs/missions/harvest_sim.yaml" mission)
string(REGEX REPLACE "\ntime_limit_s: [0-9]+" "\ntime_limit_s: 1" mission "${mission}")
file(WRITE "${tmp}/quick.yaml" "${mission}")

function(dronebee expect)
  execute_process(COMMAND ${CMD} ${ARGN} WORKING_DIRECTORY "${tmp}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL expect)
    file(REMOVE_RECURSE "${tmp}")
    message(FATAL_ERROR "dronebee ${ARGN}: exit code ${rc}, expected ${expect}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(out "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect_same_summary a b)
  file(READ "${tmp}/${a}" ja)
  file(READ "${tmp}/${b}" jb)
  string(REGEX REPLACE "\"wall_time_s\":[-+0-9.eE]+" "" ja "${ja}")
  string(REGEX REPLACE "\"wall_time_s\":[-+0-9.eE]+" "" jb "${jb}")
  if(NOT ja STREQUAL jb)
    file(REMOVE_RECURSE "${tmp}")
    message(FATAL_ERROR "${a} and ${b} differ (wall times aside):\n${ja}\n----\n${jb}")
  endif()
endfunction()

set(fly experiment harvest --config quick.yaml --trials 1 --jobs 1 --quiet)
dronebee(0 ${fly} --json full.json)
dronebee(0 ${fly} --shard 1/2 --jsonl p1.jsonl)
dronebee(0 ${fly} --shard 2/2 --jsonl p2.jsonl)
# In the order of the seeds, as the run's trials are...
dronebee(0 experiment merge p2.jsonl p1.jsonl --json merged.json)
expect_same_summary(full.json merged.json)
# ... and in the order of the trials named, all found.
dronebee(0 experiment merge p2.jsonl p1.jsonl --config quick.yaml --trials 1 --json merged_named.json)
if(out MATCHES "warning")
  message(FATAL_ERROR "merge warned:\n${out}")
endif()
expect_same_summary(full.json merged_named.json)

# Shard 1 holds trials 1, 3 and 5; keep the first and half of the second, as a run stopped while
# writing it leaves the file.
file(READ "${tmp}/p1.jsonl" part)
string(FIND "${part}" "\n" end)
math(EXPR half "${end} + 40")
string(SUBSTRING "${part}" 0 ${half} cut)
file(WRITE "${tmp}/cut.jsonl" "${cut}")
dronebee(0 ${fly} --shard 1/2 --resume --jsonl cut.jsonl --json resumed.json)
if(NOT out MATCHES "resume: 1 of 3 missions already in cut.jsonl, 2 to fly")
  message(FATAL_ERROR "resume did not skip the finished mission:\n${out}")
endif()
dronebee(0 experiment merge cut.jsonl p2.jsonl --json merged_again.json)
expect_same_summary(full.json merged_again.json)
file(REMOVE_RECURSE "${tmp}")
