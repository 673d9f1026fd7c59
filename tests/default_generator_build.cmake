# `cmake -S <source> -B <dir>` with CMake's default generator (Unix Makefiles here), then `cmake --build`: the
# library and the boundary probe, as a newcomer's first build would (tools and tests off, to keep it short).
#   cmake -DSOURCE=<repo> -DWORK_DIR=<scratch> -P default_generator_build.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK_DIR}" -DCHARCOAL_BUILD_TOOLS=OFF
                        -DCHARCOAL_BUILD_TESTS=OFF -DCHARCOAL_BUILD_BENCHMARKS=OFF
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "configure with the default generator failed (${status}):\n${out}\n${err}")
endif()
file(READ "${WORK_DIR}/CMakeCache.txt" cache)
string(REGEX MATCH "CMAKE_GENERATOR:INTERNAL=[^\n]*" generator "${cache}")
message(STATUS "${generator}")
include(ProcessorCount)
ProcessorCount(jobs)
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}" --parallel ${jobs}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "build with the default generator failed (${status}):\n${out}\n${err}")
endif()
if(NOT EXISTS "${WORK_DIR}/libcharcoal.a")
    message(FATAL_ERROR "the build succeeded but left no ${WORK_DIR}/libcharcoal.a")
endif()
message(STATUS "default generator: configured and built ${WORK_DIR}/libcharcoal.a")
file(REMOVE_RECURSE "${WORK_DIR}")
