# demo.*: the end-to-end demo on sketch photos (tools/demo) and the
# sketchsim renderer of given lines it draws them with.
contour_add_gtest(demo_tests PREFIX demo.
  SOURCES
    drift_sketch_test.cpp
    field_run_test.cpp
    isolated_contacts_test.cpp
    given_lines_test.cpp
    mesh_render_test.cpp
    outline_filter_test.cpp
  LIBS contour_demo contour_sketchsim contour_synth contour_core)
