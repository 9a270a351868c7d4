# Benchmarks of the mesh module.
contour_add_benchmark(bench_mesh bench_mesh.cpp)
