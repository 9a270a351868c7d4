# CONTOUR_SANITIZE: ASan + UBSan over everything this project compiles, with
# no recovery, so the first finding fails the test that triggered it.
if(CONTOUR_SANITIZE)
  set(contour_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${contour_sanitize_flags})
  add_link_options(${contour_sanitize_flags})
endif()
