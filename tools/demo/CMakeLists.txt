# Demo data generators: the synthetic bodies' sections as P.csv.
add_executable(make_sections make_sections.cpp)
target_link_libraries(make_sections PRIVATE contour_synth contour_core)
contour_enable_warnings(make_sections)
