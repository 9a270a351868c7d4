# contour_enable_warnings(<target>): the project's warning set on one target.
# A function rather than an INTERFACE library, so nothing leaks into the
# exported link interface of installed targets.
function(contour_enable_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>
                                           $<$<COMPILE_LANGUAGE:CXX>:-Wold-style-cast>)
  if(CONTOUR_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
