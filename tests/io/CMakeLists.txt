# tests/io: the CSV formats of the `contour` program (docs/FILE_FORMATS.md).
contour_add_gtest(io_tests PREFIX io.
  SOURCES
    csv_robustness_test.cpp
    lines_csv_test.cpp
    normals_csv_test.cpp
    pins_csv_test.cpp
    polyline_csv_test.cpp
  LIBS contour_core)
