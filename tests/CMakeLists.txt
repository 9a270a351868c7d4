# Tests. ctest names start with the layer they test (core., capi., package.,
# lint., and later normals., georef., capture., tablet_app.), so that
# `ctest -R ^georef` selects a layer.
find_package(GTest REQUIRED)
include(GoogleTest)

# contour_add_gtest(<target> PREFIX <prefix.> SOURCES ... [LIBS ...])
function(contour_add_gtest target)
  cmake_parse_arguments(arg "" "PREFIX" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main ${arg_LIBS})
  target_compile_definitions(${target} PRIVATE CONTOUR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               CONTOUR_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  contour_enable_warnings(${target})
  gtest_discover_tests(${target} TEST_PREFIX ${arg_PREFIX} DISCOVERY_MODE PRE_TEST
                       PROPERTIES ENVIRONMENT "CONTOUR_TEST_TMPDIR=${CMAKE_CURRENT_BINARY_DIR}/tmp")
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

contour_add_gtest(core_tests PREFIX core.
  SOURCES
    core/atomic_file_test.cpp
    core/freed_memory_test.cpp
    core/image_header_test.cpp
    core/image_io_test.cpp
    core/image_test.cpp
    core/opencv_bridge_test.cpp
    core/parallel_jobs_test.cpp
    core/polyline_test.cpp
    core/status_test.cpp
  LIBS contour_core ${CONTOUR_OPENCV_TARGETS})
# opencv_bridge_test reaches the internal bridge header.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/libcontour/src)

add_subdirectory(support)
add_subdirectory(io)
add_subdirectory(synth)
add_subdirectory(normals)
add_subdirectory(model)
add_subdirectory(mesh)
add_subdirectory(pipeline)
add_subdirectory(bench)
add_subdirectory(vectorize)
add_subdirectory(georef)
add_subdirectory(demo)
add_subdirectory(capture)
add_subdirectory(cli)
add_subdirectory(capi)
add_subdirectory(tablet_app)
add_subdirectory(lint)
add_subdirectory(fuzz)
# package.*: install into a scratch prefix and build a consumer against it,
# as a user of the installed package would.
add_test(NAME package.find_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer/project
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DC_COMPILER=${CMAKE_C_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(package.find_package_consumer PROPERTIES TIMEOUT 600)
