# Synthetic analytic bodies and their sections: test data for tests, benchmarks and the demo.
# Built like the core (no exceptions), but not part of it and not installed.
add_library(contour_synth STATIC
    src/bent_lens.cpp
    src/body.cpp
    src/drift_windows.cpp
    src/ellipsoidal_lens.cpp
    src/folded_vein.cpp
    src/implicit_body.cpp
    src/marching_squares.cpp
    src/merged_lenses.cpp
    src/mesh_clip.cpp
    src/mine_sections.cpp
    src/noise.cpp
    src/placement.cpp
    src/section.cpp
    src/standard_bodies.cpp
    src/surface_projection.cpp
    src/thin_steep_tabular.cpp
)
target_include_directories(contour_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(contour_synth PUBLIC contour_core)
target_compile_options(contour_synth PRIVATE -fno-exceptions)
# Optimised even in Debug: the jets (Eigen 3x3 algebra per operation) run ~300
# times slower at -O0, which turns the sanitizer test run from seconds into
# a quarter of an hour. The sanitizers still instrument every line.
target_compile_options(contour_synth PRIVATE $<$<CONFIG:Debug>:-O2>)
contour_enable_warnings(contour_synth)
