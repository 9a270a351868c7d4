# Sources of the mesh module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
    src/mesh/back_to_back_triangles.cpp
    src/mesh/cube_polygonizer.cpp
    src/mesh/dxf.cpp
    src/mesh/full_grid_sampler.cpp
    src/mesh/isosurface_builder.cpp
    src/mesh/marching_cubes.cpp
    src/mesh/mesh_checks.cpp
    src/mesh/mesh_distance.cpp
    src/mesh/mesh_file.cpp
    src/mesh/narrow_band_sampler.cpp
    src/mesh/node_evaluator.cpp
    src/mesh/obj.cpp
    src/mesh/ply.cpp
    src/mesh/remesh.cpp
    src/mesh/simplify.cpp
    src/mesh/stl.cpp
    src/mesh/surpac.cpp
    src/mesh/text_scan.cpp
    src/mesh/triangle_grid.cpp
    src/mesh/vertex_normals.cpp
    src/mesh/weld.cpp
)
# meshoptimizer (Debian's libmeshoptimizer-dev) does the simplification; linked by path so the
# installed package config needs no extra find module.
find_path(CONTOUR_MESHOPTIMIZER_INCLUDE_DIR meshoptimizer.h REQUIRED)
find_library(CONTOUR_MESHOPTIMIZER_LIBRARY NAMES meshoptimizer REQUIRED)
target_include_directories(contour_core PRIVATE ${CONTOUR_MESHOPTIMIZER_INCLUDE_DIR})
target_link_libraries(contour_core PRIVATE ${CONTOUR_MESHOPTIMIZER_LIBRARY})
