# The OpenCV modules the core uses. Debian's OpenCVConfig.cmake comes with
# libopencv-dev, which is not Multi-Arch; a cross build (toolchains/) may set
# CONTOUR_OPENCV_MANUAL to find the per-module libraries without it.
set(CONTOUR_OPENCV_MODULES core imgproc imgcodecs ximgproc calib3d)

if(NOT CONTOUR_OPENCV_MANUAL)
  find_package(OpenCV 4 REQUIRED COMPONENTS ${CONTOUR_OPENCV_MODULES})
  set(CONTOUR_OPENCV_TARGETS)
  foreach(module IN LISTS CONTOUR_OPENCV_MODULES)
    list(APPEND CONTOUR_OPENCV_TARGETS opencv_${module})
  endforeach()
else()
  find_path(CONTOUR_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  set(CONTOUR_OPENCV_TARGETS)
  foreach(module IN LISTS CONTOUR_OPENCV_MODULES)
    find_library(CONTOUR_OPENCV_${module}_LIBRARY NAMES opencv_${module} REQUIRED)
    add_library(opencv_${module} UNKNOWN IMPORTED)
    set_target_properties(opencv_${module} PROPERTIES IMPORTED_LOCATION "${CONTOUR_OPENCV_${module}_LIBRARY}"
                                                      INTERFACE_INCLUDE_DIRECTORIES "${CONTOUR_OPENCV_INCLUDE_DIR}")
    list(APPEND CONTOUR_OPENCV_TARGETS opencv_${module})
  endforeach()
endif()
