# The core: everything from vectorization to remeshing. Depends on Eigen and
# OpenCV only; knows nothing of cameras, SDL or ImGui.

# The only translation units that may include OpenCV (see src/opencv_bridge.hpp).
# They alone are compiled with exceptions; tests/lint checks the rule. A module
# whose files need OpenCV appends them here in its sources.cmake.
set(CONTOUR_OPENCV_SOURCES
    src/image_io.cpp
)

configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

add_library(contour_core STATIC
    src/atomic_file.cpp
    src/freed_memory.cpp
    src/image.cpp
    src/image_header.cpp
    src/parallel_jobs.cpp
    src/polyline.cpp
    src/status.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
)
add_library(contour::core ALIAS contour_core)
# Each module lists its own sources (one owner per file list).
include(src/io/sources.cmake)
include(src/normals/sources.cmake)
include(src/model/sources.cmake)
include(src/mesh/sources.cmake)
include(src/georef/sources.cmake)
include(src/pipeline/sources.cmake)
include(src/vectorize/sources.cmake)
target_sources(contour_core PRIVATE ${CONTOUR_OPENCV_SOURCES})
set_target_properties(contour_core PROPERTIES EXPORT_NAME core)
target_include_directories(contour_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(contour_core PUBLIC cxx_std_20)
target_link_libraries(contour_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE ${CONTOUR_OPENCV_TARGETS})
target_compile_options(contour_core PRIVATE -fno-exceptions)
set_source_files_properties(${CONTOUR_OPENCV_SOURCES} PROPERTIES COMPILE_OPTIONS -fexceptions)
contour_enable_warnings(contour_core)

# For tests/lint: the list above, relative to the source root.
set(CONTOUR_OPENCV_SOURCES_FOR_LINT)
foreach(source IN LISTS CONTOUR_OPENCV_SOURCES)
  list(APPEND CONTOUR_OPENCV_SOURCES_FOR_LINT libcontour/${source})
endforeach()
set(CONTOUR_OPENCV_SOURCES_FOR_LINT "${CONTOUR_OPENCV_SOURCES_FOR_LINT}" PARENT_SCOPE)
