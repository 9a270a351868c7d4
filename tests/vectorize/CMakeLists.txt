# tests/vectorize: the vectorization pipeline (issue 5), its steps, and its
# quality on simulated sketches (tools/sketchsim).
contour_add_gtest(vectorize_tests PREFIX vectorize.
  SOURCES
    bad_input_test.cpp
    crop_test.cpp
    polyline_steps_test.cpp
    sketch_quality_test.cpp
    thinning_test.cpp
    tracing_test.cpp
  LIBS contour_core contour_sketchsim ${CONTOUR_OPENCV_TARGETS})
# The step tests reach the internal step headers.
target_include_directories(vectorize_tests PRIVATE ${PROJECT_SOURCE_DIR}/libcontour/src)
