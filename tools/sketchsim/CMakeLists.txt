# Simulated logging sketches with ground truth, for the vectorization and
# capture tests and benchmarks. A tool, not part of the core: it uses OpenCV
# directly and may throw.
add_library(contour_sketchsim STATIC
    src/score.cpp
    src/sketch.cpp
)
target_include_directories(contour_sketchsim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(contour_sketchsim PUBLIC contour_core PRIVATE ${CONTOUR_OPENCV_TARGETS})
# Optimised in Debug too: the sanitizer test run draws a few dozen pages.
target_compile_options(contour_sketchsim PRIVATE $<$<CONFIG:Debug>:-O2>)
contour_enable_warnings(contour_sketchsim)

add_executable(sketchsim_write src/write_sketches.cpp)
target_link_libraries(sketchsim_write PRIVATE contour_sketchsim)
contour_enable_warnings(sketchsim_write)
