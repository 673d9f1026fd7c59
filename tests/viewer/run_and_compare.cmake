# The steps the viewer's panel tests share (run_viewer_panel_test.cmake, run_viewer_panel_room_test.cmake),
# included by those ctest-time scripts, which set WORK_DIR and CHARCOAL first.
#
# run(): tests/run_command.cmake, in WORK_DIR.
include("${CMAKE_CURRENT_LIST_DIR}/../run_command.cmake")

# same_image(<what> <actual> <expected>): bit for bit, no pixel may differ at all (charcoal diff exit 0 with
# both thresholds at 0); the heat map is kept beside <actual>.
function(same_image what actual expected)
    run("${what}" "${CHARCOAL}" diff "${actual}" "${expected}" --fail 0 --warn 0 --diff "${actual}.diff.png")
endfunction()
