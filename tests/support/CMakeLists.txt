# tests/support: readers for the cross-section data sets in ../shared/data, for
# tests and development (namespace contour::testdata). Not installed.
add_library(contour_test_support STATIC
    src/claudius.cpp
    src/csl.cpp
    src/edge_chains.cpp
    src/multitopo.cpp
    src/plane_geometry.cpp
    src/text_tokens.cpp
)
target_include_directories(contour_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(contour_test_support PUBLIC contour_core)
contour_enable_warnings(contour_test_support)

contour_add_gtest(testdata_tests PREFIX testdata.
  SOURCES
    claudius_test.cpp
    csl_test.cpp
    edge_chains_test.cpp
    multitopo_test.cpp
  LIBS contour_test_support)
target_include_directories(testdata_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
