# The viewer's panel beside a 1080p picture, not over it (tests/CMakeLists.txt), run by ctest as
#   cmake -DVIEWER=<charcoal_viewer> -DCHARCOAL=<charcoal> -DOIIOTOOL=<oiiotool> -DWORK_DIR=<dir>
#         -P run_viewer_panel_room_test.cmake
# A 1920x1080 `charcoal gbuffer` frame opened with the default window (the frame and the panel's room beside
# it, tools/viewer/scene.h) under validation in a virtual X server, the panel shown. The window's last frame
# as presented, panel included (--window-screenshot), must hold the drawing (--screenshot, copied before the
# panel is drawn) bit for bit right of the panel's 396 pixels, and the panel must be there, left of it:
# a strip of the window's dark panel, not the paper.
cmake_minimum_required(VERSION 3.21)

foreach(name VIEWER CHARCOAL OIIOTOOL WORK_DIR)
    if(NOT DEFINED ${name} OR "${${name}}" STREQUAL "")
        message(FATAL_ERROR "run_viewer_panel_room_test: -D${name}=... is required")
    endif()
endforeach()

include("${CMAKE_CURRENT_LIST_DIR}/run_and_compare.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
run("a 1080p G-buffer" "${CHARCOAL}" gbuffer /usr/share/glmark2/models/bunny.obj --size 1920x1080 -q
    -o "${WORK_DIR}/bunny.exr")

include("${CMAKE_CURRENT_LIST_DIR}/../window_command.cmake")
charcoal_run_in_window(output "charcoal_viewer" "presented [0-9]+ frames" 2400x1200x24 "${VIEWER}"
    "${WORK_DIR}/bunny.exr" --validate --frames 3 --screenshot "${WORK_DIR}/drawing.png"
    --window-screenshot "${WORK_DIR}/window.png")
if(output STREQUAL "SKIPPED")
    return()
endif()

# The window is the frame and the panel's room: 2316x1080.
run("the window's size" "${OIIOTOOL}" --info "${WORK_DIR}/window.png")
if(NOT output MATCHES "2316 x 1080")
    message(FATAL_ERROR "the default window for a 1920x1080 frame is not 2316x1080: ${output}")
endif()
# Right of the panel's room, the drawing as it was before the panel was drawn, bit for bit.
run("the picture beside the panel" "${OIIOTOOL}" "${WORK_DIR}/window.png" --cut 1920x1080+396+0
    -o "${WORK_DIR}/picture.png")
same_image("no pixel of the panel over the picture" "${WORK_DIR}/picture.png" "${WORK_DIR}/drawing.png")
# Left of it, the panel (Dear ImGui's dark window): its mean is far from the paper's white.
run("the panel's room" "${OIIOTOOL}" "${WORK_DIR}/window.png" --cut 396x1080+0+0 --printstats)
if(NOT output MATCHES "Stats Avg: ([0-9.]+) ([0-9.]+) ([0-9.]+)")
    message(FATAL_ERROR "oiiotool printed no mean for the panel's room: ${output}")
endif()
if(CMAKE_MATCH_1 GREATER 0.7 OR CMAKE_MATCH_2 GREATER 0.7 OR CMAKE_MATCH_3 GREATER 0.7)
    message(FATAL_ERROR "the panel's room is as light as paper (mean ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} "
                        "${CMAKE_MATCH_3}): the panel was not drawn there")
endif()
message("the panel lies beside the 1080p picture, none of it over the picture")
