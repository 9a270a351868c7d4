# The C header compiles as strict C99 on its own.
add_test(NAME capi.header_is_strict_c99
         COMMAND ${CMAKE_C_COMPILER} -std=c99 -Wall -Wextra -pedantic -Werror -fsyntax-only
                 -I${PROJECT_SOURCE_DIR}/capi/include ${CMAKE_CURRENT_SOURCE_DIR}/header_c99.c)

# The shared library exports ct_* and nothing else.
add_test(NAME capi.exports_only_ct_symbols
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:contour_capi> -DNM=${CMAKE_NM}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)

add_executable(capi_smoke smoke.c)
target_link_libraries(capi_smoke PRIVATE contour_capi)
contour_enable_warnings(capi_smoke)
add_test(NAME capi.smoke_from_c COMMAND capi_smoke)

# The model and mesh entry points, called through contour.h against the
# shared library (the core is linked too, only for test data and file helpers).
contour_add_gtest(capi_model_tests PREFIX capi.
  SOURCES
    model_api_test.cpp
    ../normals/ellipsoid_sections.cpp
  LIBS contour_capi contour_core)
