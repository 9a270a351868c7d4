# CONTOUR_SANITIZE: ASan + UBSan over everything this project compiles, with
# no recovery, so the first finding fails the test that triggered it.
if(CONTOUR_SANITIZE)
  set(contour_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${contour_sanitize_flags})
  add_link_options(${contour_sanitize_flags})
  # clang links the ASan runtime statically into executables only, so a shared
  # library's __asan_* references stay undefined until it is loaded: lift
  # --no-undefined for shared libraries. As a link item, -z undefs comes after
  # the target's own link options and so wins over them.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    link_libraries("$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,SHARED_LIBRARY>:-Wl,-z,undefs>")
    # A C program linked by the C driver gets no C++ UBSan runtime, which the C
    # ABI library's instrumented C++ needs: link it (and libstdc++) everywhere.
    add_link_options(-fsanitize-link-c++-runtime)
    link_libraries(stdc++)
  endif()
endif()
