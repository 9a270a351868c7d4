# tests/cli: the `contour` program's public contracts, run as a user would.
contour_add_gtest(cli_tests PREFIX cli.
  SOURCES
    model_command_test.cpp
    ../normals/ellipsoid_sections.cpp
  LIBS contour_core)
target_compile_definitions(cli_tests PRIVATE CONTOUR_CLI="$<TARGET_FILE:contour>")
add_dependencies(cli_tests contour)
