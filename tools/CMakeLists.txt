# The `contour` command-line program and the benchmarks.
add_subdirectory(synth)
add_subdirectory(sketchsim)
add_subdirectory(contour)
add_subdirectory(demo)
add_subdirectory(model_probe)  # arm64 against x86-64 (docs/ARM.md)
if(CONTOUR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
