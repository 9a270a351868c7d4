# The camera layer (issue 9): one FrameSource interface in front of V4L2,
# libcamera and a simulated source. Built with -fno-exceptions like the core;
# no OpenCV here (MJPEG goes through the core's image decoder).
add_library(contour_capture STATIC
    src/frame.cpp
    src/frame_conversion.cpp
)
add_library(contour::capture ALIAS contour_capture)
target_include_directories(contour_capture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(contour_capture PUBLIC contour_core)
target_compile_options(contour_capture PRIVATE -fno-exceptions)
contour_enable_warnings(contour_capture)
