# Run by CTest (see CMakeLists.txt): install → configure an outside consumer →
# build → run → check its PNG exists and is not empty.
file(REMOVE_RECURSE "${WORK_DIR}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/samples/embed" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/tessera-embed" "${WORK_DIR}/embed.png")
file(SIZE "${WORK_DIR}/embed.png" size)
if(size LESS 1000)
  message(FATAL_ERROR "embed.png is only ${size} bytes")
endif()
message(STATUS "installed package consumed; embed.png is ${size} bytes")
