# tests/vectorize: the vectorization pipeline (issue 5), its steps, and its
# quality on simulated sketches (tools/sketchsim).
contour_add_gtest(vectorize_tests PREFIX vectorize.
  SOURCES
    bad_input_test.cpp
    attributes_test.cpp
    crop_test.cpp
    options_test.cpp
    polyline_steps_test.cpp
    sketch_quality_test.cpp
    sketchsim_test.cpp
    sketchsim_write_test.cpp
    spur_join_test.cpp
    text_and_dirt_test.cpp
    thinning_test.cpp
    tracing_test.cpp
  LIBS contour_core contour_sketchsim ${CONTOUR_OPENCV_TARGETS})
# The step tests reach the internal step headers.
target_include_directories(vectorize_tests PRIVATE ${PROJECT_SOURCE_DIR}/libcontour/src)
target_compile_definitions(vectorize_tests PRIVATE SKETCHSIM_WRITE="$<TARGET_FILE:sketchsim_write>")
add_dependencies(vectorize_tests sketchsim_write)
# `contour vectorize` run as a user would, beside tests/cli/vectorize_command_test.cpp.
contour_add_gtest(vectorize_command_input_tests PREFIX vectorize.
  SOURCES vectorize_command_input_test.cpp
  LIBS contour_core ${CONTOUR_OPENCV_TARGETS})
target_compile_definitions(vectorize_command_input_tests PRIVATE CONTOUR_CLI="$<TARGET_FILE:contour>")
add_dependencies(vectorize_command_input_tests contour)
