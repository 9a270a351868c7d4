# Writes the ABI description of the built library: the exported ct_*
# functions and the public types they reach, nothing of the C++ inside.
#   cmake -DLIBRARY=libcontour.so -DHEADERS=capi/include -DOUT=file.abi -P abidw.cmake
execute_process(COMMAND abidw --exported-interfaces-only --headers-dir "${HEADERS}" --drop-private-types
                        --no-corpus-path --no-show-locs --no-comp-dir-path --out-file "${OUT}" "${LIBRARY}"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "abidw failed (${rc}): ${err}")
endif()
