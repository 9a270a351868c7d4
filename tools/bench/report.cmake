# The benchmark report's own programs (issue 8): the paper's Table 1 on the synthetic cases, and
# the route a user would otherwise take (PCA + MST orientation + Poisson, CGAL) on the same cases.
# tools/bench/run_benchmarks.sh runs both; report.py reads their JSON.
add_library(contour_bench_cases STATIC synthetic_cases.cpp)
target_link_libraries(contour_bench_cases PUBLIC contour_core contour_synth)
target_compile_options(contour_bench_cases PRIVATE -fno-exceptions)
contour_enable_warnings(contour_bench_cases)

add_executable(table1 table1.cpp)
target_link_libraries(table1 PRIVATE contour_bench_cases)
target_compile_options(table1 PRIVATE -fno-exceptions)
contour_enable_warnings(table1)

# CGAL's headers are heavy and throw: one translation unit, built only where Debian's libcgal-dev is.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  include(CGAL_Eigen3_support)
  add_executable(poisson_compare poisson_compare.cpp)
  target_link_libraries(poisson_compare PRIVATE contour_bench_cases CGAL::CGAL CGAL::Eigen3_support)
  contour_enable_warnings(poisson_compare)
else()
  message(STATUS "CGAL not found: tools/bench/poisson_compare is not built (Debian: libcgal-dev)")
endif()
# The test of table1's JSON (bench.*) is added in tests/bench, where testing is enabled.
