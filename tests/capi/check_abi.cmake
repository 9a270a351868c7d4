# Fails when the built library differs from the checked-in ABI baseline
# (capi/abi/libcontour.so.N.abi) in anything but added functions: a removed
# or changed function, or a changed public struct (appending a field to a
# versioned struct included: that is deliberate, so refresh the baseline with
# tools/update_abi_baseline.sh in the same commit). New functions are
# reported, not failed.
include(${SOURCE_DIR}/capi/abi/abidw.cmake)  # writes ${OUT}
execute_process(COMMAND abidiff --no-show-locs "${BASELINE}" "${OUT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE report ERROR_VARIABLE err)
# abidiff's exit status is a bit field: 1 error, 2 usage, 4 ABI change, 8 incompatible change.
math(EXPR error_bits "${rc} & 3")
math(EXPR incompatible "${rc} & 8")
if(NOT error_bits EQUAL 0)
  message(FATAL_ERROR "abidiff failed (${rc}): ${err}")
endif()
# libabigail counts only removed symbols as incompatible (8); a struct
# member changing type is merely "a change" (4), so read the summary too.
if(NOT incompatible EQUAL 0 OR report MATCHES "[1-9][0-9]* Removed" OR report MATCHES "[1-9][0-9]* Changed")
  message(FATAL_ERROR "the ABI differs from ${BASELINE}:\n${report}")
endif()
if(NOT rc EQUAL 0)
  message(STATUS "compatible ABI additions (refresh the baseline when releasing):\n${report}")
endif()
