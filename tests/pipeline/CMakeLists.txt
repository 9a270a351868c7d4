# tests/pipeline: the whole modelling pipeline against the true surfaces of the synthetic bodies.
contour_add_gtest(pipeline_tests PREFIX pipeline.
  SOURCES
    mine_quality_test.cpp
  LIBS contour_core contour_synth)
