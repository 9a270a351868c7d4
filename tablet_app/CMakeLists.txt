# The field-tablet app (issue 10): Dear ImGui 1.86 + SDL2 + OpenGL 3.3 over the C ABI.
if(NOT TARGET contour_capture)
  message(STATUS "tablet_app/: needs the camera layer (CONTOUR_BUILD_CAPTURE=ON); not built")
  return()
endif()
# Debian's libimgui-dev ships a static libimgui.a with the SDL2 and OpenGL3
# backends compiled in and an imgui.pc, but no CMake config: pkg-config it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CONTOUR_IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(CONTOUR_SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(CONTOUR_SQLITE REQUIRED IMPORTED_TARGET sqlite3)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)

# Everything but the window and the screens: the store, the session, the
# script, touch handling. Tested without a display.
find_package(Threads REQUIRED)
add_library(contour_tablet_logic STATIC
    src/camera_feed.cpp
    src/demo_sketches.cpp
    src/elide_text.cpp
    src/frame_times.cpp
    src/model_worker.cpp
    src/orbit_view.cpp
    src/pointer_pacer.cpp
    src/preview_converter.cpp
    src/project_store.cpp
    src/script.cpp
    src/script_runner.cpp
    src/session.cpp
    src/sqlite_db.cpp
    src/touch_input.cpp
    src/worker_priority.cpp
)
target_include_directories(contour_tablet_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The core only for Status/Result and the atomic file writer, capture/ for the camera;
# all geology goes through the C ABI.
target_link_libraries(contour_tablet_logic PUBLIC contour_capi contour_capture contour_core PkgConfig::CONTOUR_SQLITE
                                           PkgConfig::CONTOUR_IMGUI PkgConfig::CONTOUR_SDL2 Threads::Threads)
target_compile_options(contour_tablet_logic PRIVATE -fno-exceptions)
contour_enable_warnings(contour_tablet_logic)


add_executable(contour_tablet_demo src/demo_main.cpp)
target_link_libraries(contour_tablet_demo PRIVATE contour_tablet_logic)
target_compile_options(contour_tablet_demo PRIVATE -fno-exceptions)
contour_enable_warnings(contour_tablet_demo)

# The app: the window, the screens, touch input and the scripted mode.
add_executable(contour_tablet
    src/gl_texture.cpp
    src/main.cpp
    src/mesh_renderer.cpp
    src/screens_capture.cpp
    src/screens_common.cpp
    src/screens_georef.cpp
    src/screens_model.cpp
    src/screens_sketch.cpp
    src/screenshot.cpp
    src/theme.cpp
)
target_link_libraries(contour_tablet PRIVATE contour_tablet_logic PkgConfig::CONTOUR_IMGUI PkgConfig::CONTOUR_SDL2
                                             OpenGL::GL ${CMAKE_DL_LIBS})
target_compile_options(contour_tablet PRIVATE -fno-exceptions)
contour_enable_warnings(contour_tablet)
