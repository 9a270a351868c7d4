# bench.*: the benchmark report's programs give the JSON report.py reads, with sane numbers
# (tools/bench/check_table1.cmake); never their timings. Built with CONTOUR_BUILD_BENCH only.
if(TARGET table1)
  add_test(NAME bench.table1.SmallestCase
           COMMAND ${CMAKE_COMMAND} -DTABLE1=$<TARGET_FILE:table1> -DCASE=paper_bent_lens
                   -P ${PROJECT_SOURCE_DIR}/tools/bench/check_table1.cmake)
  set_tests_properties(bench.table1.SmallestCase PROPERTIES TIMEOUT 600)
endif()
