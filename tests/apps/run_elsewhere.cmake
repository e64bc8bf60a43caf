# Runs CMD ARGS from a fresh folder outside the repository (made here, removed after), as a user
# who installed dronebee and stands anywhere. @TMP@ in ARGS is that folder. Checks the exit code
# (EXPECT: one code or the list of acceptable ones) and MATCH / NOMATCH (regexes on stdout and
# stderr together). DRONEBEE_CONFIG_DIR is unset, unless CONFIG_SEED is given: then it points at
# a second fresh folder holding configs/missions/harvest_sim.yaml (SRC's, with that seed), which
# names the rest of the configs as the repository's does (found in the source tree).
cmake_minimum_required(VERSION 3.16)  # IN_LIST, in script mode too
if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
  set(base "$ENV{TMPDIR}")
else()
  set(base /tmp)
endif()
execute_process(COMMAND mktemp -d "${base}/dronebee-cli-XXXXXX" OUTPUT_VARIABLE tmp OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE mk)
if(NOT mk EQUAL 0 OR NOT IS_DIRECTORY "${tmp}")
  message(FATAL_ERROR "cannot make a temporary folder in ${base}")
endif()
file(MAKE_DIRECTORY "${tmp}/work")
unset(ENV{DRONEBEE_CONFIG_DIR})
if(DEFINED CONFIG_SEED)
  file(READ "${SRC}/configs/missions/harvest_sim.yaml" mission)
  string(REGEX REPLACE "\nseed: [0-9]+" "\nseed: ${CONFIG_SEED}" mission "${mission}")
  file(WRITE "${tmp}/data/configs/missions/harvest_sim.yaml" "${mission}")
  set(ENV{DRONEBEE_CONFIG_DIR} "${tmp}/data")
endif()
string(REPLACE "@TMP@" "${tmp}" ARGS "${ARGS}")
execute_process(COMMAND ${CMD} ${ARGS} WORKING_DIRECTORY "${tmp}/work"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE "${tmp}")
set(report "in ${tmp}/work: ${CMD} ${ARGS}\nexit code ${rc}\nstdout:\n${out}\nstderr:\n${err}")
if(NOT rc IN_LIST EXPECT)
  message(FATAL_ERROR "expected exit code ${EXPECT}; ${report}")
endif()
if(NOT "${MATCH}" STREQUAL "" AND NOT "${out}${err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match '${MATCH}'; ${report}")
endif()
if(NOT "${NOMATCH}" STREQUAL "" AND "${out}${err}" MATCHES "${NOMATCH}")
  message(FATAL_ERROR "output matches '${NOMATCH}'; ${report}")
endif()
