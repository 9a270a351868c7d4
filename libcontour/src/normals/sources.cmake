# Sources of the normals module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
    src/normals/ball_sums.cpp
    src/normals/doubts.cpp
    src/normals/network.cpp
    src/normals/node_pca.cpp
    src/normals/normal_estimator.cpp
    src/normals/orientation.cpp
    src/normals/piece_interpolation.cpp
    src/normals/segment_distance.cpp
    src/normals/segment_pairs.cpp
)
