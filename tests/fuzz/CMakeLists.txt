# fuzz.*: libFuzzer harnesses, one per file parser and two over the C API (models; sketches).
#
# With CONTOUR_BUILD_FUZZERS (the clang sanitizer build) each harness links
# libFuzzer and gets two tests: fuzz.<name>.run fuzzes for a few seconds from a
# copy of corpus/<name>/ made in the build tree, and fuzz.<name>.regressions
# replays corpus/<name>/ and regressions/<name>/. In every other build the same
# harness links replay_main.cpp instead and fuzz.<name>.replay replays both
# folders, so inputs that once crashed are rerun by the plain test run too.
set(CONTOUR_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz.<name>.run test fuzzes")
# A fixed seed makes the test run explore the same inputs first on every
# machine, so CI does not fail at random on a finding nobody has seen yet.
# 0 lets libFuzzer pick a new seed each run: use it, with more seconds, to hunt.
set(CONTOUR_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed for fuzz.<name>.run (0: a random seed each run)")
set(fuzz_script ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)

# contour_add_fuzzer(<name> SOURCE <harness.cpp> MAX_LEN <bytes> LIBS ...)
# MAX_LEN is also the harness's own early refusal (FUZZ_MAX_LEN), so libFuzzer
# never spends runs on inputs the harness would skip.
function(contour_add_fuzzer name)
  cmake_parse_arguments(arg "" "SOURCE;MAX_LEN" "LIBS" ${ARGN})
  set(target fuzz_${name})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(CONTOUR_BUILD_FUZZERS)
    add_executable(${target} ${arg_SOURCE})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${arg_SOURCE} replay_main.cpp)
  endif()
  target_link_libraries(${target} PRIVATE ${arg_LIBS})
  target_compile_definitions(${target} PRIVATE FUZZ_MAX_LEN=${arg_MAX_LEN})
  contour_enable_warnings(${target})
  if(CONTOUR_BUILD_FUZZERS)
    add_test(NAME fuzz.${name}.run
             COMMAND ${CMAKE_COMMAND} -DMODE=run -DFUZZER=$<TARGET_FILE:${target}> -DCORPUS=${corpus}
                     -DREGRESSIONS=${regressions} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name}
                     -DMAX_LEN=${arg_MAX_LEN} -DSECONDS=${CONTOUR_FUZZ_SECONDS} -DSEED=${CONTOUR_FUZZ_SEED} -P ${fuzz_script})
    add_test(NAME fuzz.${name}.regressions
             COMMAND ${CMAKE_COMMAND} -DMODE=replay -DFUZZER=$<TARGET_FILE:${target}> -DCORPUS=${corpus}
                     -DREGRESSIONS=${regressions} -P ${fuzz_script})
    math(EXPR timeout "${CONTOUR_FUZZ_SECONDS} * 4 + 60")
    set_tests_properties(fuzz.${name}.run PROPERTIES TIMEOUT ${timeout})
  else()
    add_test(NAME fuzz.${name}.replay
             COMMAND ${CMAKE_COMMAND} -DMODE=replay -DFUZZER=$<TARGET_FILE:${target}> -DCORPUS=${corpus}
                     -DREGRESSIONS=${regressions} -P ${fuzz_script})
  endif()
endfunction()

# 64 KiB is far beyond any structure these text parsers track per line or
# record, and keeps each run's inputs fast; images get 1 MiB.
contour_add_fuzzer(polyline_csv SOURCE polyline_csv_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
contour_add_fuzzer(lines_csv SOURCE lines_csv_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
contour_add_fuzzer(pins_csv SOURCE pins_csv_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
contour_add_fuzzer(normals_csv SOURCE normals_csv_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
contour_add_fuzzer(ply SOURCE ply_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
contour_add_fuzzer(obj SOURCE obj_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
contour_add_fuzzer(stl SOURCE stl_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
contour_add_fuzzer(dxf SOURCE dxf_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
contour_add_fuzzer(surpac SOURCE surpac_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
contour_add_fuzzer(image_header SOURCE image_header_fuzzer.cpp MAX_LEN 1048576 LIBS contour_core)
contour_add_fuzzer(image_decode SOURCE image_decode_fuzzer.cpp MAX_LEN 1048576 LIBS contour_core)
contour_add_fuzzer(sketch_json SOURCE sketch_json_fuzzer.cpp MAX_LEN 65536 LIBS contour_core)
# A C API program of a few hundred calls needs far less than 4 KiB.
contour_add_fuzzer(capi SOURCE capi_fuzzer.cpp MAX_LEN 4096 LIBS contour_capi)
contour_add_fuzzer(capi_sketch SOURCE capi_sketch_fuzzer.cpp MAX_LEN 4096 LIBS contour_capi)
