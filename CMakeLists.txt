cmake_minimum_required(VERSION 3.25)

# The version of the C ABI (capi/) is separate: see CONTOUR_ABI_VERSION below.
project(contour VERSION 0.1.0 DESCRIPTION "Geological logging sketches to implicit orebody models" LANGUAGES C CXX)

option(CONTOUR_BUILD_TESTS "Build the test suite (GoogleTest, ctest)" ON)
option(CONTOUR_BUILD_BENCH "Build the benchmarks in tools/bench (Google Benchmark)" ON)
option(CONTOUR_BUILD_CAPTURE "Build the camera layer (V4L2, libcamera, simulated)" ON)
option(CONTOUR_BUILD_APP "Build the field-tablet app (Dear ImGui + SDL2)" ON)
option(CONTOUR_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI turns this on)" OFF)
option(CONTOUR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer, no recovery" OFF)
option(CONTOUR_BUILD_FUZZERS "Build the libFuzzer harnesses in tests/fuzz (clang, needs CONTOUR_SANITIZE)" OFF)
option(CONTOUR_CLANG_TIDY "Run clang-tidy (.clang-tidy) on every C++ file as it compiles" OFF)

# The soname's number: bumped only when the C ABI changes incompatibly
# (capi/abi/ holds the baseline the tests compare against).
set(CONTOUR_ABI_VERSION 0)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Only the ct_* functions of the C ABI are exported; everything else is hidden.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(ContourWarnings)
include(ContourSanitizers)
include(ContourFuzzers)

find_program(CONTOUR_CCACHE ccache)
if(CONTOUR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${CONTOUR_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CONTOUR_CCACHE}")
endif()

if(CONTOUR_CLANG_TIDY)
  find_program(CONTOUR_CLANG_TIDY_EXE NAMES clang-tidy clang-tidy-14 REQUIRED)
  set(CMAKE_CXX_CLANG_TIDY "${CONTOUR_CLANG_TIDY_EXE}")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
include(ContourFindOpenCV)

add_subdirectory(libcontour)
add_subdirectory(capi)
add_subdirectory(tools)
if(CONTOUR_BUILD_CAPTURE)
  add_subdirectory(capture)
endif()
if(CONTOUR_BUILD_APP)
  add_subdirectory(tablet_app)
endif()
if(CONTOUR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(ContourInstall)
