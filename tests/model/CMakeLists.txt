# tests/model: constraints, the dense and partition-of-unity RBF solvers, model updates.
contour_add_gtest(model_tests PREFIX model.
  SOURCES
    append_constraints_test.cpp
    constraints_test.cpp
    dense_rbf_test.cpp
    growing_cholesky_test.cpp
    id_table_test.cpp
    kd_tree_test.cpp
    partition_test.cpp
    rbf_model_test.cpp
    rbf_terms_test.cpp
    rbf_updates_test.cpp
    shared_data_test.cpp
  LIBS contour_core contour_test_support)
# The solver tests reach the internal headers of libcontour/src/model.
target_include_directories(model_tests PRIVATE ${PROJECT_SOURCE_DIR}/libcontour/src/model)
# The Hermite RBF study (docs/HERMITE.md): its own program, as it needs tools/synth's bodies.
contour_add_gtest(hermite_tests PREFIX model. SOURCES hermite_rbf_test.cpp hermite_comparison_test.cpp LIBS contour_core contour_test_support contour_synth)
target_include_directories(hermite_tests PRIVATE ${PROJECT_SOURCE_DIR}/libcontour/src/model)
