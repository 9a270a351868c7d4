# tablet_app.*: the field-tablet app's store, input handling and scripted sessions.
if(NOT TARGET contour_tablet)
  return()  # CONTOUR_BUILD_APP or CONTOUR_BUILD_CAPTURE is off
endif()
contour_add_gtest(tablet_app_tests PREFIX tablet_app.
  SOURCES
    camera_feed_test.cpp
    elide_text_test.cpp
    frame_times_test.cpp
    input_and_script_test.cpp
    kept_model_test.cpp
    project_store_test.cpp
    scripted_app_test.cpp
    session_script_test.cpp
    store_crash_test.cpp
    worker_priority_test.cpp
  LIBS contour_tablet_logic)
# The scripted-mode tests run the app itself.
add_dependencies(tablet_app_tests contour_tablet)
target_compile_definitions(tablet_app_tests PRIVATE CONTOUR_TABLET_APP="$<TARGET_FILE:contour_tablet>")
