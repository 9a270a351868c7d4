# Benchmarks of the whole modelling pipeline, on tools/synth's bodies.
contour_add_benchmark(bench_pipeline bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE contour_synth)
