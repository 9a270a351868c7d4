# tests/cli: the `contour` program's public contracts, run as a user would.
contour_add_gtest(cli_tests PREFIX cli.
  SOURCES
    model_command_test.cpp
    ../normals/ellipsoid_sections.cpp
  LIBS contour_core)
target_compile_definitions(cli_tests PRIVATE CONTOUR_CLI="$<TARGET_FILE:contour>")
add_dependencies(cli_tests contour)
# `contour georef` (issue 6): ctest names start with georef. like the rest of that layer.
contour_add_gtest(georef_cli_tests PREFIX georef.
  SOURCES
    georef_command_test.cpp
    ../normals/ellipsoid_sections.cpp
  LIBS contour_core)
target_compile_definitions(georef_cli_tests PRIVATE CONTOUR_CLI="$<TARGET_FILE:contour>")
add_dependencies(georef_cli_tests contour)
# `contour vectorize` (issue 5): ctest names start with vectorize. like the rest of that layer.
contour_add_gtest(vectorize_cli_tests PREFIX vectorize.
  SOURCES
    vectorize_command_test.cpp
  LIBS contour_core contour_sketchsim)
target_compile_definitions(vectorize_cli_tests PRIVATE CONTOUR_CLI="$<TARGET_FILE:contour>")
add_dependencies(vectorize_cli_tests contour)
