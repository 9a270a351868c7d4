# OpenCV, which throws, is included only by the translation units that are
# compiled with exceptions and guard every call; elsewhere no throw or try.
add_test(NAME lint.opencv_and_exceptions_confined
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 "-DALLOWED=${CONTOUR_OPENCV_SOURCES_FOR_LINT}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_opencv_confined.cmake)
