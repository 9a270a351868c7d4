# The `contour` command-line program and the benchmarks.
add_subdirectory(synth)
add_subdirectory(sketchsim)
add_subdirectory(contour)
add_subdirectory(demo)
if(CONTOUR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
