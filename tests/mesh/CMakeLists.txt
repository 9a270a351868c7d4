# tests/mesh: marching cubes, mesh checks, remeshing, mesh files.
contour_add_gtest(mesh_tests PREFIX mesh.
  SOURCES
    back_to_back_triangles_test.cpp
    cube_polygonizer_test.cpp
    marching_cubes_test.cpp
    mesh_checks_test.cpp
    mesh_file_test.cpp
    remesh_test.cpp
    simplify_retry_test.cpp
  LIBS contour_core)
# back_to_back_triangles_test, cube_polygonizer_test and simplify_retry_test reach internal headers of the module.
target_include_directories(mesh_tests PRIVATE ${PROJECT_SOURCE_DIR}/libcontour/src)
