# tests/normals: the cross-contour normal estimation (issue 3).
contour_add_gtest(normals_tests PREFIX normals.
  SOURCES
    ball_sums_test.cpp
    ellipsoid_sections.cpp
    estimator_test.cpp
    flat_lists_test.cpp
    network_test.cpp
    piece_interpolation_test.cpp
    segment_distance_test.cpp
    segment_pairs_test.cpp
    spatial_grid_test.cpp
    shared_data_test.cpp
    synthetic_bodies_test.cpp
  LIBS contour_core contour_test_support contour_synth)
target_include_directories(normals_tests PRIVATE ${PROJECT_SOURCE_DIR}/libcontour/src)
