# Benchmarks of the normals module.
contour_add_benchmark(bench_normals bench_normals.cpp)
