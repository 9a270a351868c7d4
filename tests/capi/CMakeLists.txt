# The C header compiles as strict C99 on its own.
add_test(NAME capi.header_is_strict_c99
         COMMAND ${CMAKE_C_COMPILER} -std=c99 -Wall -Wextra -pedantic -Werror -fsyntax-only
                 -I${PROJECT_SOURCE_DIR}/capi/include ${CMAKE_CURRENT_SOURCE_DIR}/header_c99.c)

# The shared library exports ct_* and nothing else.
add_test(NAME capi.exports_only_ct_symbols
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:contour_capi> -DNM=${CMAKE_NM}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)

# Its soname is libcontour.so.CT_ABI_VERSION.
add_test(NAME capi.soname_is_the_abi_version
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:contour_capi> -DREADELF=${CMAKE_READELF}
                 -DHEADER=${PROJECT_SOURCE_DIR}/capi/include/contour.h
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_soname.cmake)

add_executable(capi_smoke smoke.c)
target_link_libraries(capi_smoke PRIVATE contour_capi)
contour_enable_warnings(capi_smoke)
add_test(NAME capi.smoke_from_c COMMAND capi_smoke)

# The model and mesh entry points, called through contour.h against the
# shared library (the core is linked too, only for test data and file helpers).
contour_add_gtest(capi_model_tests PREFIX capi.
  SOURCES
    argument_validation_test.cpp
    error_state_test.cpp
    georef_residuals_test.cpp
    model_api_test.cpp
    model_update_test.cpp
    sketch_api_test.cpp
    ../normals/ellipsoid_sections.cpp
  LIBS contour_capi contour_core)

# The C example builds a model and writes a mesh that loads back.
add_test(NAME capi.example_model_from_sections
         COMMAND ${CMAKE_COMMAND} -DEXAMPLE=$<TARGET_FILE:model_from_sections>
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tmp/example_lens.ply
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)

# The Python binding (capi/python, ctypes) against this build's library.
# Debian's interpreter: the binding must work with what apt installs. Not in
# sanitizer builds: an uninstrumented interpreter cannot load an ASan library
# (the C++ tests above cover the same entry points there).
if(NOT CONTOUR_SANITIZE)
find_program(CONTOUR_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CONTOUR_PYTHON3)
  find_program(CONTOUR_PYTHON3 NAMES python3 REQUIRED)
endif()
add_test(NAME capi.python_binding
         COMMAND ${CONTOUR_PYTHON3} -m unittest discover -v -s ${PROJECT_SOURCE_DIR}/capi/python/tests)
set_tests_properties(capi.python_binding PROPERTIES
  ENVIRONMENT "CONTOUR_LIBRARY=$<TARGET_FILE:contour_capi>;PYTHONPATH=${PROJECT_SOURCE_DIR}/capi/python;PYTHONDONTWRITEBYTECODE=1")
endif()

# The ABI against the checked-in baseline (abidw/abidiff from abigail-tools).
# GCC builds only: the baseline is GCC's debug info, and another compiler
# describes the same types differently.
if(CMAKE_C_COMPILER_ID STREQUAL "GNU" AND NOT CONTOUR_SANITIZE)
  add_test(NAME capi.abi_matches_baseline
           COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:contour_capi> -DHEADERS=${PROJECT_SOURCE_DIR}/capi/include
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tmp/current.abi
                   -DBASELINE=${PROJECT_SOURCE_DIR}/capi/abi/libcontour.so.${CONTOUR_ABI_VERSION}.abi
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_abi.cmake)
  # The check itself fails on incompatible changes (a baseline altered as if
  # the library had swapped struct members, dropped a function, renamed its soname).
  # The baseline is x86-64's: elsewhere every library would differ from it anyway.
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    add_test(NAME capi.abi_check_refuses_incompatible_changes
             COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:contour_capi> -DHEADERS=${PROJECT_SOURCE_DIR}/capi/include
                     -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tmp/abi_can_fail
                     -DBASELINE=${PROJECT_SOURCE_DIR}/capi/abi/libcontour.so.${CONTOUR_ABI_VERSION}.abi
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_abi_can_fail.cmake)
  endif()
endif()
