# Fails unless LIBRARY's soname is libcontour.so.N with N the CT_ABI_VERSION
# of HEADER: programs link against the soname, so it must change exactly when
# the ABI version does.
#   cmake -DLIBRARY=... -DREADELF=readelf -DHEADER=capi/include/contour.h -P check_soname.cmake
file(STRINGS "${HEADER}" define REGEX "^#define CT_ABI_VERSION [0-9]+")
if(NOT define MATCHES "CT_ABI_VERSION ([0-9]+)")
  message(FATAL_ERROR "no CT_ABI_VERSION in ${HEADER}")
endif()
set(ABI_VERSION "${CMAKE_MATCH_1}")
execute_process(COMMAND ${READELF} -d ${LIBRARY} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "readelf failed: ${err}")
endif()
if(NOT out MATCHES "\\(SONAME\\)[^\n]*\\[([^]\n]*)\\]")
  message(FATAL_ERROR "${LIBRARY} has no soname")
endif()
set(soname "${CMAKE_MATCH_1}")
if(NOT soname STREQUAL "libcontour.so.${ABI_VERSION}")
  message(FATAL_ERROR "soname is '${soname}', expected 'libcontour.so.${ABI_VERSION}' (CT_ABI_VERSION)")
endif()
message(STATUS "soname ${soname}")
