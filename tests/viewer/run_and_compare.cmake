# The steps the viewer's panel tests share (run_viewer_panel_test.cmake, run_viewer_panel_room_test.cmake),
# included by those ctest-time scripts, which set WORK_DIR and CHARCOAL first.
#
# run(<what> <command> [args...]): runs the command in WORK_DIR, prints it and its output, and fails the test
# on a non-zero exit status; sets `output` in the caller to the command's output.
function(run what)
    string(REPLACE ";" " " shown "${ARGN}")
    message("== ${what}: ${shown}")
    execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status
                    OUTPUT_VARIABLE output ERROR_VARIABLE output)
    string(STRIP "${output}" output)
    if(output)
        message("${output}")
    endif()
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "${what} failed (exit status ${status}); files kept in ${WORK_DIR}")
    endif()
    set(output "${output}" PARENT_SCOPE)
endfunction()

# same_image(<what> <actual> <expected>): bit for bit, no pixel may differ at all (charcoal diff exit 0 with
# both thresholds at 0); the heat map is kept beside <actual>.
function(same_image what actual expected)
    run("${what}" "${CHARCOAL}" diff "${actual}" "${expected}" --fail 0 --warn 0 --diff "${actual}.diff.png")
endfunction()
