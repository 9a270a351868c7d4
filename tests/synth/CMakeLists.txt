# tests/synth: the analytic bodies, their sections and drift windows, the noise.
contour_add_gtest(synth_tests PREFIX synth.
  SOURCES
    bodies_test.cpp
    drift_windows_test.cpp
    mine_sections_test.cpp
    noise_test.cpp
    placement_test.cpp
    section_test.cpp
  LIBS contour_synth)
