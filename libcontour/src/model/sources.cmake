# Sources of the model module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
    src/model/append_constraints.cpp
    src/model/constraints.cpp
    src/model/dense_rbf.cpp
    src/model/dense_rbf_moved.cpp
    src/model/growing_cholesky.cpp
    src/model/hermite_rbf.cpp
    src/model/kd_tree.cpp
    src/model/partition_cells.cpp
    src/model/partition_of_unity.cpp
    src/model/rbf_model.cpp
    src/model/rbf_terms.cpp
    src/model/sphere_tree.cpp
)
