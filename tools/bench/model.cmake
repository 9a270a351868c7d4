# Benchmarks of the model module. The analytic ellipsoid sections are shared with tests/model.
contour_add_benchmark(bench_model bench_model.cpp)
target_include_directories(bench_model PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
