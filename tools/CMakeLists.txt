# The `contour` command-line program and the benchmarks.
add_subdirectory(synth)
add_subdirectory(contour)
if(CONTOUR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
