# The consumer-package test: install the main build into a scratch prefix, build tests/consumer against
# it, and check that charcoal_add_image_test passes on its golden, fails on a perturbed golden (keeping
# the actual and heat-map images and naming the driver), and rewrites the golden under
# CHARCOAL_UPDATE_GOLDENS=1 (creating its directory when it is missing).
#   cmake -DMAIN_BUILD=... -DCONSUMER_SOURCE=... -DGOLDEN=... -DMODEL=... -DWORK_DIR=... -DGENERATOR=...
#         -DCTEST=... -P run_consumer_test.cmake
cmake_minimum_required(VERSION 3.21)

foreach(required MAIN_BUILD CONSUMER_SOURCE GOLDEN MODEL WORK_DIR GENERATOR CTEST)
    if(NOT ${required})
        message(FATAL_ERROR "run_consumer_test: -D${required}=... is required")
    endif()
endforeach()

set(prefix "${WORK_DIR}/prefix")
set(source "${WORK_DIR}/source")
set(build "${WORK_DIR}/build")
set(golden "${source}/goldens/bunny.png")
set(test_dir "${build}/image-tests/bunny_default")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${source}/goldens")
file(COPY_FILE "${CONSUMER_SOURCE}/CMakeLists.txt" "${source}/CMakeLists.txt")
file(COPY_FILE "${MODEL}" "${source}/bunny.obj")
file(COPY_FILE "${GOLDEN}" "${golden}")

function(run what expected_status)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
    message("== ${what}: exit status ${status}\n${output}")
    if(expected_status STREQUAL "0" AND NOT status EQUAL 0)
        message(FATAL_ERROR "${what} failed (exit status ${status}); expected success")
    elseif(expected_status STREQUAL "nonzero" AND status EQUAL 0)
        message(FATAL_ERROR "${what} succeeded; expected it to fail")
    endif()
    set(output "${output}" PARENT_SCOPE)
endfunction()

function(expect_in text part)
    string(FIND "${text}" "${part}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "expected '${part}' in the output above")
    endif()
endfunction()

# The consumer's ctest, never in update mode unless asked: the outer ctest may run with it set.
set(ctest "${CMAKE_COMMAND}" -E env --unset=CHARCOAL_UPDATE_GOLDENS "${CTEST}" --test-dir "${build}"
          --output-on-failure)
set(ctest_update "${CMAKE_COMMAND}" -E env CHARCOAL_UPDATE_GOLDENS=1 "${CTEST}" --test-dir "${build}"
                 --output-on-failure)

run("install the main build" 0 "${CMAKE_COMMAND}" --install "${MAIN_BUILD}" --prefix "${prefix}")
run("configure the consumer" 0 "${CMAKE_COMMAND}" -S "${source}" -B "${build}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${prefix}")
run("build the consumer" 0 "${CMAKE_COMMAND}" --build "${build}")
file(GLOB generated "${test_dir}/test-*.cmake")
file(READ "${generated}" test_file)
expect_in("${test_file}" "${prefix}/bin/charcoal") # the installed executable, through charcoal::cli

run("the golden passes" 0 ${ctest})
expect_in("${output}" "Passed")
file(READ "${test_dir}/log.txt" log)
# PASS, or WARNING when this CPU's llvmpipe moved pixels within the tolerance (docs/determinism.md).
if(NOT log MATCHES "charcoal diff: (PASS|WARNING)")
    message(FATAL_ERROR "expected 'charcoal diff: PASS' or 'WARNING' in ${test_dir}/log.txt:\n${log}")
endif()
expect_in("${log}" "driver ")

# A perturbed golden: the same bunny with more smudge.
run("perturb the golden" 0 "${prefix}/bin/charcoal" render "${source}/bunny.obj" -o "${golden}" --size 256x256
    --ratio 0.8 -q)
run("the perturbed golden fails" nonzero ${ctest})
expect_in("${output}" "FAILURE")
expect_in("${output}" "driver ")
expect_in("${output}" "heat map: ${test_dir}/diff.png")
foreach(kept "${test_dir}/actual.png" "${test_dir}/diff.png" "${test_dir}/log.txt")
    if(NOT EXISTS "${kept}")
        message(FATAL_ERROR "a failing image test must keep ${kept}")
    endif()
endforeach()

run("CHARCOAL_UPDATE_GOLDENS=1 rewrites it" 0 ${ctest_update})
file(SHA256 "${golden}" golden_hash)
file(SHA256 "${test_dir}/actual.png" actual_hash)
if(NOT golden_hash STREQUAL actual_hash)
    message(FATAL_ERROR "CHARCOAL_UPDATE_GOLDENS=1 did not copy the actual image over the golden")
endif()
run("the rewritten golden passes" 0 ${ctest})

# A missing golden (and its directory) fails with the command to create it, which then works.
file(REMOVE_RECURSE "${source}/goldens")
run("a missing golden fails" nonzero ${ctest})
expect_in("${output}" "CHARCOAL_UPDATE_GOLDENS=1 ctest -R")
run("CHARCOAL_UPDATE_GOLDENS=1 creates it" 0 ${ctest_update})
run("the created golden passes" 0 ${ctest})
message("consumer package test: all steps behaved")
