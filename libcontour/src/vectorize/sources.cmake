# Sources of the vectorize module (paths relative to libcontour/).
# Steps that call OpenCV (each call inside detail::guard_opencv):
list(APPEND CONTOUR_OPENCV_SOURCES
    src/vectorize/bilateral_filter.cpp
    src/vectorize/crop.cpp
    src/vectorize/illumination.cpp
    src/vectorize/morphology.cpp
    src/vectorize/otsu_threshold.cpp
)
target_sources(contour_core PRIVATE
    src/vectorize/component_classifier.cpp
    src/vectorize/douglas_peucker.cpp
    src/vectorize/ink_components.cpp
    src/vectorize/sharp_turn_split.cpp
    src/vectorize/skeleton_graph.cpp
    src/vectorize/spur_removal.cpp
    src/vectorize/staircase_removal.cpp
    src/vectorize/vectorize.cpp
    src/vectorize/vectorize_options.cpp
    src/vectorize/thinning.cpp
)
# The pixel loops (thinning, tracing, labelling) are optimised in Debug too:
# at -O0 the sanitizer run of the quality tests takes several times longer.
# The sanitizers still instrument every line.
set_source_files_properties(
    src/vectorize/component_classifier.cpp
    src/vectorize/ink_components.cpp
    src/vectorize/skeleton_graph.cpp
    src/vectorize/spur_removal.cpp
    src/vectorize/staircase_removal.cpp
    src/vectorize/thinning.cpp
    PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Debug>:-O2>)
