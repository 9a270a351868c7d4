# Proves that check_abi.cmake fails on incompatible changes: it runs the check
# of the built library against copies of the baseline altered as if the library
# had swapped two struct members, dropped a function, or changed its soname,
# and fails unless each of those checks fails with the ABI report.
#   cmake -DLIBRARY=... -DHEADERS=... -DSOURCE_DIR=... -DBASELINE=... -DWORK=dir -P check_abi_can_fail.cmake
file(READ "${BASELINE}" baseline)
file(MAKE_DIRECTORY "${WORK}")

# tamper(<name> <what the library would have done> <from> <to> [<from> <to>]...)
function(tamper name what)
  set(text "${baseline}")
  set(pairs ${ARGN})
  while(pairs)
    list(POP_FRONT pairs from to)
    string(FIND "${text}" "${from}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${name}: '${from}' is not in ${BASELINE}: update this test's alterations")
    endif()
    string(REPLACE "${from}" "${to}" text "${text}")
  endwhile()
  set(altered "${WORK}/${name}.abi")
  file(WRITE "${altered}" "${text}")
  execute_process(COMMAND ${CMAKE_COMMAND} -DLIBRARY=${LIBRARY} -DHEADERS=${HEADERS} -DSOURCE_DIR=${SOURCE_DIR}
                          -DOUT=${WORK}/${name}.current.abi -DBASELINE=${altered}
                          -P ${CMAKE_CURRENT_LIST_DIR}/check_abi.cmake
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "the ABI check passed a library that ${what}")
  endif()
  if(NOT err MATCHES "the ABI differs from")
    message(FATAL_ERROR "${name}: the ABI check failed for another reason:\n${err}")
  endif()
  message(STATUS "${name}: refused as it should be (${what})")
endfunction()

# Swapping the names of two members at the same offsets is what the library
# would show had it swapped the members themselves.
tamper(swapped_members "swapped two members of ct_georef_report"
       "name='polylines_added'" "name='polylines_tmp'"
       "name='polylines_replaced'" "name='polylines_added'"
       "name='polylines_tmp'" "name='polylines_replaced'")
# A baseline function the library lacks: the library dropped it.
tamper(removed_function "no longer exports a released function"
       "ct_model_stats_get" "ct_model_stats_query")
tamper(changed_soname "changed its soname without a new baseline"
       "soname='libcontour.so." "soname='libcontour-old.so.")
