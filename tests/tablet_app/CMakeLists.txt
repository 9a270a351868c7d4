# tablet_app.*: the field-tablet app's store, input handling and scripted sessions.
contour_add_gtest(tablet_app_tests PREFIX tablet_app.
  SOURCES
    project_store_test.cpp
    session_script_test.cpp
    store_crash_test.cpp
  LIBS contour_tablet_logic)
