# tests/georef: sketch frames, image fits, georeferencing and SKETCH.json (issue 6).
contour_add_gtest(georef_tests PREFIX georef.
  SOURCES
    georeference_test.cpp
    image_fit_test.cpp
    json_parser_test.cpp
    sketch_frame_test.cpp
    sketch_json_test.cpp
  LIBS contour_core)
# json_parser_test reaches the internal JSON reader.
target_include_directories(georef_tests PRIVATE ${PROJECT_SOURCE_DIR}/libcontour/src/georef)
