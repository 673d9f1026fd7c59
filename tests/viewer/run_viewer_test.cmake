# One charcoal_viewer test (tests/CMakeLists.txt), run by ctest as
#   cmake -DVIEWER=<charcoal_viewer> -DCHARCOAL=<charcoal> -DMODEL=<mesh> -DSIZE=<WxH> -DFRAMES=<N>
#         -DFAIL=<T> -DWORK_DIR=<dir> [-DRESIZE_AT=<N>,<WxH>] [-DEXTRA=<flag,flag,...>] -P run_viewer_test.cmake
# The viewer presents FRAMES frames in a window under validation (xvfb-run, as the engine sample's window
# test: tests/window_command.cmake) and writes its last frame, read back from the swapchain image. Exit 0,
# no validation message, FRAMES presented. Then `charcoal render` draws the same model, camera and Params at
# the size the window ended at (RESIZE_AT's after a resize), both with the EXTRA flags (commas between them),
# and `charcoal diff` compares the two: any pixel
# off by more than FAIL fails; a smaller difference passes with the report's WARNING.
# With -DGBUFFER=<flag,flag,...> the viewer opens an EXR instead: `charcoal gbuffer` writes the model's
# G-buffer at SIZE with those flags (a camera), and `charcoal composite` of it is the reference.
# Skipped ("SKIPPED: ", SKIP_REGULAR_EXPRESSION) when no X server can be had.
cmake_minimum_required(VERSION 3.21)

foreach(name VIEWER CHARCOAL MODEL SIZE FRAMES FAIL WORK_DIR)
    if(NOT DEFINED ${name} OR "${${name}}" STREQUAL "")
        message(FATAL_ERROR "run_viewer_test: -D${name}=... is required")
    endif()
endforeach()

function(run what)
    string(REPLACE ";" " " shown "${ARGN}")
    message("== ${what}: ${shown}")
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
    string(STRIP "${output}" output)
    if(output)
        message("${output}")
    endif()
    set(status "${status}" PARENT_SCOPE)
    set(output "${output}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(shot "${WORK_DIR}/viewer.png")
set(reference "${WORK_DIR}/render.png")
string(REPLACE "," ";" extra "${EXTRA}")
set(shown "${MODEL}")
if(DEFINED GBUFFER)
    string(REPLACE "," ";" gbuffer_flags "${GBUFFER}")
    set(shown "${WORK_DIR}/gbuffer.exr")
    run("the model's G-buffer" "${CHARCOAL}" gbuffer "${MODEL}" -o "${shown}" --size ${SIZE} -q ${gbuffer_flags})
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "charcoal gbuffer failed (exit status ${status})")
    endif()
endif()
set(viewer_args "${shown}" --validate --size ${SIZE} --frames ${FRAMES} --screenshot "${shot}" ${extra})
set(final_size ${SIZE})
if(RESIZE_AT)
    string(REPLACE "," ";" resize "${RESIZE_AT}")
    list(GET resize 1 final_size)
    list(APPEND viewer_args --resize-at ${resize})
endif()

include("${CMAKE_CURRENT_LIST_DIR}/../window_command.cmake")
charcoal_run_in_window(output "charcoal_viewer" "presented ${FRAMES} frames" 640x480x24 "${VIEWER}" ${viewer_args})
if(output STREQUAL "SKIPPED")
    return()
endif()

if(DEFINED GBUFFER)
    run("the same files, offline" "${CHARCOAL}" composite "${shown}" -o "${reference}" --validate -q ${extra})
else()
    run("the same view, offline" "${CHARCOAL}" render "${MODEL}" -o "${reference}" --size ${final_size} --validate -q ${extra})
endif()
if(NOT status EQUAL 0 OR NOT EXISTS "${reference}")
    message(FATAL_ERROR "the offline reference failed (exit status ${status})")
endif()

# Sizes that differ (a resize that did not happen) are diff's exit status 3: a failure like any other.
run("viewer against render" "${CHARCOAL}" diff "${shot}" "${reference}" --fail ${FAIL} --warn 1e-6
    --diff "${WORK_DIR}/diff.png")
if(NOT status EQUAL 0 AND NOT status EQUAL 1)
    message(FATAL_ERROR "the viewer's frame differs from charcoal render's (diff exit status ${status}); "
                        "images kept in ${WORK_DIR}")
endif()
message("viewer frame matches the offline drawing at ${final_size}")
