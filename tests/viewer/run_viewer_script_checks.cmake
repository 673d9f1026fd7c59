# charcoal_viewer's scripted input as a script's author relies on it (tests/CMakeLists.txt), run by ctest as
#   cmake -DVIEWER=<charcoal_viewer> -DCHARCOAL=<charcoal> -DWORK_DIR=<dir> -P run_viewer_script_checks.cmake
# A step the panel cannot take is refused before the window opens, naming the line; a step the panel
# refuses while playing fails the run; steps the run ends before are said; a widget below a small window's
# edge is scrolled to; a frame of a sequence that cannot be read is said and scrubbed past, the last good
# frame kept. Each run in a virtual X server of its own (tests/window_command.cmake).
cmake_minimum_required(VERSION 3.21)

foreach(name VIEWER CHARCOAL WORK_DIR)
    if(NOT DEFINED ${name} OR "${${name}}" STREQUAL "")
        message(FATAL_ERROR "run_viewer_script_checks: -D${name}=... is required")
    endif()
endforeach()
include("${CMAKE_CURRENT_LIST_DIR}/../window_command.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(cube /usr/share/glmark2/models/cube.3ds)

# expect(<label> <exit status> <regex> <script text> [viewer args...]): the viewer run with the script must
# end with that status and print something matching the regex.
function(expect label want regex script)
    string(MAKE_C_IDENTIFIER "${label}" name)
    file(WRITE "${WORK_DIR}/${name}.script" "${script}")
    charcoal_window_command(command 1280x1024x24 "${VIEWER}" ${ARGN} --script "${WORK_DIR}/${name}.script")
    if(NOT command)
        message("SKIPPED: ${CHARCOAL_WINDOW_SKIP_HINT}")
        return()
    endif()
    execute_process(COMMAND ${command} WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status
                    OUTPUT_VARIABLE output ERROR_VARIABLE output)
    message("== ${label}: exit ${status}\n${output}")
    charcoal_window_unavailable(unavailable "${output}")
    if(unavailable)
        message("SKIPPED: no X server could be started for ${label}")
        return()
    endif()
    if(NOT status EQUAL want)
        message(FATAL_ERROR "${label}: exit status ${status}, expected ${want}")
    endif()
    if(NOT output MATCHES "${regex}")
        message(FATAL_ERROR "${label}: expected output matching '${regex}'")
    endif()
    if(output MATCHES "validation")
        message(FATAL_ERROR "${label} printed validation messages")
    endif()
endfunction()

expect("a value out of range" 1 "script '[^']*', line 2: set ratio 5: expected a number from 0 to 1"
       "wait 1\nset ratio 5\nquit\n" ${cube} --validate)
expect("a list set instead of chosen" 1 "line 1: 'grain' is a list: choose grain ITEM \\(one of coherent, classic\\)"
       "set grain classic\nquit\n" ${cube} --validate)
expect("a combination the pass refuses" 1
       "script step 'set paper-light.z -1' failed: refused: paper-light = -0.2,0.25,-1: z must be > 0"
       "set paper-light.z -1\nquit\n" ${cube} --validate)
# Issue #28: the panel offered a light direction for files shaded by their own beauty, which ignore it.
set(blender_exr "${CMAKE_CURRENT_LIST_DIR}/../data/blender/cycles_multilayer.exr")
expect("a light for a file its beauty shades" 1 "script step 'set light.x 0.5': the panel has no widget 'light.x'"
       "wait 1\nset light.x 0.5\nquit\n" ${blender_exr} --validate)
expect("steps the run ends before" 0 "the script's steps from 'wait 100' on were not played: the run ended after 3 frames"
       "wait 100\nquit\n" ${cube} --validate --frames 3)
expect("a widget below the window's edge" 0 "command: [^\n]* render [^\n]*--size 320x200"
       "click \"Copy command line\"\nwait 2\nquit\n" ${cube} --validate --size 320x200)

# A three-frame sequence whose second frame is cut short, as an unfinished render leaves it.
execute_process(COMMAND "${CHARCOAL}" gbuffer /usr/share/glmark2/models/bunny.obj --frames 1-3 --turntable
                        --size 64x48 -q -o "${WORK_DIR}/seq/g.####.exr" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "charcoal gbuffer failed (exit status ${status})")
endif()
execute_process(COMMAND head -c 2000 "${WORK_DIR}/seq/g.0002.exr" OUTPUT_FILE "${WORK_DIR}/cut.exr")
file(RENAME "${WORK_DIR}/cut.exr" "${WORK_DIR}/seq/g.0002.exr")
expect("a frame that cannot be read" 0
       "g.0002.exr'[^\n]*; frame 2 is not shown \\(frame 1 stays\\).*presented [0-9]+ frames"
       "set frame 2\nwait 2\nset frame 3\nwait 2\nquit\n" "${WORK_DIR}/seq/g.####.exr" --validate
       --screenshot "${WORK_DIR}/last.png")
# The last step shows frame 3, read as if frame 2 had never been there.
execute_process(COMMAND "${CHARCOAL}" composite "${WORK_DIR}/seq/g.####.exr" --frames 3 -q
                        -o "${WORK_DIR}/reference.####.png" RESULT_VARIABLE status)
execute_process(COMMAND "${CHARCOAL}" diff "${WORK_DIR}/last.png" "${WORK_DIR}/reference.0003.png" --fail 0
                        --warn 0 RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "after the unreadable frame, frame 3 is not what composite draws of it")
endif()
