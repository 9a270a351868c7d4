# Benchmarks (Google Benchmark). tools/bench/run_benchmarks.sh runs them and
# regenerates docs/BENCHMARKS.md; never assert on time in tests.
find_package(benchmark REQUIRED)

function(contour_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE contour_core benchmark::benchmark)
  contour_enable_warnings(${name})
endfunction()

contour_add_benchmark(bench_image_io bench_image_io.cpp)
target_link_libraries(bench_image_io PRIVATE ${CONTOUR_OPENCV_TARGETS})

# Each module's benchmarks (one owner per file).
include(normals.cmake)
include(model.cmake)
include(mesh.cmake)
include(pipeline.cmake)
include(vectorize.cmake)
include(report.cmake)
