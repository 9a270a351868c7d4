# Benchmarks of the vectorize module (issue 5): the whole pipeline on a 12 MP
# photo, and the thinning against OpenCV's ximgproc.
contour_add_benchmark(bench_vectorize bench_vectorize.cpp)
target_link_libraries(bench_vectorize PRIVATE contour_sketchsim ${CONTOUR_OPENCV_TARGETS})
