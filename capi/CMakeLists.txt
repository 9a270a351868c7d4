# The stable C ABI: libcontour.so.<CONTOUR_ABI_VERSION>, exporting ct_* only.
add_library(contour_capi SHARED
    src/capi_errors.cpp
    src/capi_mesh.cpp
    src/capi_model.cpp
    src/capi_sketch.cpp
    src/capi_version.cpp
)
add_library(contour::contour ALIAS contour_capi)
set_target_properties(contour_capi PROPERTIES
    OUTPUT_NAME contour
    EXPORT_NAME contour
    VERSION ${PROJECT_VERSION}
    SOVERSION ${CONTOUR_ABI_VERSION}
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(contour_capi PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(contour_capi PRIVATE CONTOUR_BUILDING_CAPI)
target_compile_options(contour_capi PRIVATE -fno-exceptions)
# Debug info for the ABI check (tests/capi: abidw/abidiff read the public
# types from it); only these few translation units carry it.
set_source_files_properties(src/capi_errors.cpp src/capi_mesh.cpp src/capi_model.cpp src/capi_sketch.cpp src/capi_version.cpp
                            PROPERTIES COMPILE_OPTIONS -g)
# The core is linked in whole; a version script keeps every symbol but ct_*
# local, including those of the static C++ runtime pieces it pulls in.
target_link_libraries(contour_capi PRIVATE contour_core)
target_link_options(contour_capi PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/contour.map"
                                         -Wl,--no-undefined)
set_property(TARGET contour_capi APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/contour.map)
contour_enable_warnings(contour_capi)

# A C program using the ABI as a field app would (run by tests/capi).
add_executable(model_from_sections examples/model_from_sections.c)
target_link_libraries(model_from_sections PRIVATE contour_capi m)
set_target_properties(model_from_sections PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
contour_enable_warnings(model_from_sections)
