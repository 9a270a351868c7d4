if(NOT TARGET contour_capture)  # CONTOUR_BUILD_CAPTURE=OFF
  return()
endif()
# tests/capture: the camera layer (issue 9) without hardware. The V4L2 source
# runs against a fake driver (fake_v4l2_device.*) behind the V4l2Device seam;
# frames carry simulated sketches from tools/sketchsim.
contour_add_gtest(capture_tests PREFIX capture.
  SOURCES
    capture_pause_test.cpp
    fake_v4l2_device.cpp
    frame_conversion_test.cpp
    frame_queue_test.cpp
    sim_source_test.cpp
    v4l2_source_test.cpp
  LIBS contour_capture contour_sketchsim)
if(TARGET PkgConfig::LIBCAMERA)
  target_sources(capture_tests PRIVATE libcamera_test.cpp)
  target_include_directories(capture_tests PRIVATE ${PROJECT_SOURCE_DIR}/capture/src)
  target_link_libraries(capture_tests PRIVATE PkgConfig::LIBCAMERA)
endif()
# `contour capture` on the simulated source.
contour_add_gtest(capture_cli_tests PREFIX capture.
  SOURCES
    capture_command_test.cpp
  LIBS contour_core contour_sketchsim)
target_compile_definitions(capture_cli_tests PRIVATE CONTOUR_CLI="$<TARGET_FILE:contour>")
add_dependencies(capture_cli_tests contour)
