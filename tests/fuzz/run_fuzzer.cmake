# Runs one harness for tests/fuzz/CMakeLists.txt.
#   MODE=run:    fuzz SECONDS with libFuzzer's SEED from a fresh copy of CORPUS and REGRESSIONS under WORK
#                (new inputs and crash artifacts stay in the build tree).
#   MODE=replay: run every file of CORPUS and REGRESSIONS once.
file(GLOB inputs LIST_DIRECTORIES false "${CORPUS}/*" "${REGRESSIONS}/*")
if(NOT inputs)
  message(FATAL_ERROR "no seed inputs in ${CORPUS}")
endif()
if(MODE STREQUAL "run")
  file(REMOVE_RECURSE "${WORK}")
  file(MAKE_DIRECTORY "${WORK}/corpus")
  file(COPY ${inputs} DESTINATION "${WORK}/corpus")
  execute_process(COMMAND "${FUZZER}" -max_total_time=${SECONDS} -seed=${SEED} -rss_limit_mb=2048 -max_len=${MAX_LEN}
                          -timeout=10 -print_final_stats=1 "-artifact_prefix=${WORK}/" "${WORK}/corpus"
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE result)
elseif(MODE STREQUAL "replay")
  execute_process(COMMAND "${FUZZER}" ${inputs} RESULT_VARIABLE result)
else()
  message(FATAL_ERROR "MODE must be run or replay")
endif()
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (${result})")
endif()
