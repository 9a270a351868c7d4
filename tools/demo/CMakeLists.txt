# Demo data generators: the synthetic bodies' sections as P.csv.
add_executable(make_sections make_sections.cpp)
target_link_libraries(make_sections PRIVATE contour_synth contour_core)
contour_enable_warnings(make_sections)

# The end-to-end demo (docs/DEMO.md): sketch photos of drift windows, then the
# field pipeline on them. Built like the core: no exceptions.
add_library(contour_demo STATIC
    src/drift_sketch.cpp
    src/field_run.cpp
    src/isolated_contacts.cpp
    src/mesh_render.cpp
    src/outline_filter.cpp
    src/sketch_json_writer.cpp
    src/sketch_photos.cpp
    src/truth_error.cpp
)
target_include_directories(contour_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(contour_demo PUBLIC contour_core contour_synth PRIVATE contour_sketchsim)
target_compile_options(contour_demo PRIVATE -fno-exceptions)
contour_enable_warnings(contour_demo)

add_executable(contour_demo_cli demo_main.cpp)
set_target_properties(contour_demo_cli PROPERTIES OUTPUT_NAME contour_demo)
target_link_libraries(contour_demo_cli PRIVATE contour_demo)
target_compile_options(contour_demo_cli PRIVATE -fno-exceptions)
contour_enable_warnings(contour_demo_cli)
