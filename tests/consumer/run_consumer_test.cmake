cmake_minimum_required(VERSION 3.25)
# Installs the build tree into a scratch prefix, then configures, builds and
# runs tests/consumer/project against it with find_package(contour).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_C_COMPILER=${C_COMPILER})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer_c)
if(NOT last_output MATCHES "contour [0-9]+\\.[0-9]+\\.[0-9]+ abi [0-9]+")
  message(FATAL_ERROR "unexpected output from consumer_c: ${last_output}")
endif()
run(${WORK_DIR}/build/consumer_cpp)
if(NOT last_output MATCHES "segments 4")
  message(FATAL_ERROR "unexpected output from consumer_cpp: ${last_output}")
endif()
message(STATUS "consumer built and ran against ${prefix}")
