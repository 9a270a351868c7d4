# CONTOUR_BUILD_FUZZERS: libFuzzer harnesses (tests/fuzz). Needs clang and
# CONTOUR_SANITIZE, so the fuzzers come from the sanitizer build rather than a
# third build of the core. Everything is compiled with coverage
# (-fsanitize=fuzzer-no-link); only the harnesses link libFuzzer itself.
if(CONTOUR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CONTOUR_BUILD_FUZZERS needs clang (CC=clang CXX=clang++)")
  endif()
  if(NOT CONTOUR_SANITIZE)
    message(FATAL_ERROR "CONTOUR_BUILD_FUZZERS needs CONTOUR_SANITIZE=ON (the harnesses run under ASan + UBSan)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
endif()
