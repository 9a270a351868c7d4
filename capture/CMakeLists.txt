# The camera layer (issue 9): one FrameSource interface in front of V4L2,
# libcamera and a simulated source. Built with -fno-exceptions like the core;
# no OpenCV here (MJPEG goes through the core's image decoder).
add_library(contour_capture STATIC
    src/frame.cpp
    src/capture_thread.cpp
    src/frame_conversion.cpp
    src/frame_queue.cpp
    src/make_frame_source.cpp
    src/sim_source.cpp
    src/v4l2_source.cpp
)
add_library(contour::capture ALIAS contour_capture)
target_include_directories(contour_capture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(contour_capture PUBLIC contour_core Threads::Threads)
target_compile_options(contour_capture PRIVATE -fno-exceptions)
contour_enable_warnings(contour_capture)

# libcamera (Debian's 0.0.3) when pkg-config finds it; the rest builds without.
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(LIBCAMERA IMPORTED_TARGET GLOBAL libcamera)
endif()
if(LIBCAMERA_FOUND)
  message(STATUS "capture/: libcamera ${LIBCAMERA_VERSION} found, building the libcamera source")
  target_sources(contour_capture PRIVATE src/libcamera_mapping.cpp src/libcamera_source.cpp)
  target_link_libraries(contour_capture PRIVATE PkgConfig::LIBCAMERA)
  target_compile_definitions(contour_capture PUBLIC CONTOUR_HAVE_LIBCAMERA=1)
else()
  message(STATUS "capture/: libcamera not found, no libcamera source")
endif()
