# run(<what> <command> [args...]), for the ctest-time scripts (tests/integration/run_step.cmake,
# tests/viewer/run_and_compare.cmake): runs the command (in WORK_DIR when the script set one), prints it and
# its output, and fails the test on a non-zero exit status, naming WORK_DIR, whose files are kept; sets
# `output` in the caller to the command's output.
function(run what)
    string(REPLACE ";" " " shown "${ARGN}")
    message("== ${what}: ${shown}")
    set(in_dir)
    set(kept)
    if(DEFINED WORK_DIR)
        set(in_dir WORKING_DIRECTORY "${WORK_DIR}")
        set(kept "; files kept in ${WORK_DIR}")
    endif()
    execute_process(COMMAND ${ARGN} ${in_dir} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
    string(STRIP "${output}" output)
    if(output)
        message("${output}")
    endif()
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "${what} failed (exit status ${status})${kept}")
    endif()
    set(output "${output}" PARENT_SCOPE)
endfunction()
