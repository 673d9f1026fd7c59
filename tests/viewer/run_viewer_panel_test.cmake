# The viewer's panel driven by scripted input on EXR G-buffers (tests/CMakeLists.txt), run by ctest as
#   cmake -DVIEWER=<charcoal_viewer> -DCHARCOAL=<charcoal> -DMODE=blender|sequence -DDATA=<tests/data>
#         -DWORK_DIR=<dir> -P run_viewer_panel_test.cmake
# blender:  the Blender fixture opened, ratio, alpha and grain set through the panel (panel_blender.script);
# sequence: a three-frame `charcoal gbuffer` sequence, the third frame picked with the frame slider and
#           paper-relief set (scrub_sequence.script).
# The viewer runs under validation in a virtual X server (tests/window_command.cmake) and writes its last
# drawing, copied before the panel is drawn. It must equal, bit for bit (charcoal diff --fail 0 --warn 0):
# `charcoal composite` with the same parameters written out here; the command line the panel copied, run as
# it is; and (blender) `charcoal composite --preset` of the preset the panel saved.
cmake_minimum_required(VERSION 3.21)

foreach(name VIEWER CHARCOAL MODE DATA WORK_DIR)
    if(NOT DEFINED ${name} OR "${${name}}" STREQUAL "")
        message(FATAL_ERROR "run_viewer_panel_test: -D${name}=... is required")
    endif()
endforeach()

include("${CMAKE_CURRENT_LIST_DIR}/run_and_compare.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(drawing "${WORK_DIR}/viewer.png")
if(MODE STREQUAL "blender")
    set(input "${DATA}/blender/cycles_multilayer.exr")
    set(script_template "${CMAKE_CURRENT_LIST_DIR}/panel_blender.script")
    # The panel's classic grain keeps the page it had (Params{}' cream): the command line's --grain classic
    # alone would draw the article's black on white.
    set(reference_args "${input}" -o "${WORK_DIR}/reference.png" --ratio 0.35 --alpha 3.5 --grain classic
        --paper-color 0.95,0.93,0.87)
    set(reference "${WORK_DIR}/reference.png")
    set(copied_output "${WORK_DIR}/charcoal.png")
elseif(MODE STREQUAL "sequence")
    set(input "${WORK_DIR}/seq/bunny.####.exr")
    run("a three-frame sequence" "${CHARCOAL}" gbuffer /usr/share/glmark2/models/bunny.obj --frames 1-3
        --turntable --size 160x120 -q -o "${input}")
    set(script_template "${CMAKE_CURRENT_LIST_DIR}/scrub_sequence.script")
    set(reference_args "${input}" --frames 3 -o "${WORK_DIR}/reference.####.png" --paper-relief 1.2)
    set(reference "${WORK_DIR}/reference.0003.png")
    set(copied_output "${WORK_DIR}/charcoal.0003.png")
else()
    message(FATAL_ERROR "run_viewer_panel_test: MODE is blender or sequence, not '${MODE}'")
endif()
configure_file("${script_template}" "${WORK_DIR}/input.script" @ONLY)

include("${CMAKE_CURRENT_LIST_DIR}/../window_command.cmake")
charcoal_run_in_window(output "charcoal_viewer" "presented [0-9]+ frames" 1280x1024x24 "${VIEWER}" "${input}"
    --validate --script "${WORK_DIR}/input.script" --screenshot "${drawing}")
if(output STREQUAL "SKIPPED")
    return()
endif()
# Every step was played, and the panel copied a command.
file(STRINGS "${WORK_DIR}/input.script" steps REGEX "^[a-z]")
foreach(step IN LISTS steps)
    string(FIND "${output}" "script: ${step}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "the viewer did not play '${step}'")
    endif()
endforeach()
if(NOT output MATCHES "command: ([^\n]* composite [^\n]*)")
    message(FATAL_ERROR "the panel printed no command line")
endif()
set(copied "${CMAKE_MATCH_1}")
# The build tree's bin/ is not on PATH: the copied line names the charcoal beside the viewer.
get_filename_component(bin "${CHARCOAL}" DIRECTORY)
string(FIND "${copied}" "${bin}/charcoal" named)
if(NOT named EQUAL 0 AND NOT named EQUAL 1) # 1: quoted
    message(FATAL_ERROR "the copied command does not name this build's charcoal (${bin}/charcoal): ${copied}")
endif()

run("the same parameters, offline" "${CHARCOAL}" composite ${reference_args} --validate -q)
same_image("viewer against composite" "${drawing}" "${reference}")

# The copied line as a user pastes it: through a shell, the PATH as it is.
run("the copied command line" sh -c "${copied} -q")
same_image("viewer against its command line" "${drawing}" "${copied_output}")

if(MODE STREQUAL "blender")
    run("the viewer's preset" "${CHARCOAL}" composite "${input}" -o "${WORK_DIR}/preset.png"
        --preset "${WORK_DIR}/viewer-preset.json" -q)
    same_image("viewer against its preset" "${drawing}" "${WORK_DIR}/preset.png")
endif()
message("the viewer's drawing equals charcoal composite's, its command line's and its preset's")
