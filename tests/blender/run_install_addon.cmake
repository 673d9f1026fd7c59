# The add-on's install command as docs/blender.md gives it, run from a folder that is not the repository's
# (issue #28: the path in it was relative, so from elsewhere it printed a traceback and Blender exited 0),
# into a fresh user's Blender folders; then a second Blender must find the add-on enabled.
#   cmake -DBLENDER=... -DSCRIPT=tools/blender/install_addon.py -DWORK=dir -P run_install_addon.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/elsewhere")
set(ENV{BLENDER_USER_CONFIG} "${WORK}/user/config")
set(ENV{BLENDER_USER_SCRIPTS} "${WORK}/user/scripts")
execute_process(COMMAND "${BLENDER}" -b --python-exit-code 1 --python "${SCRIPT}"
    WORKING_DIRECTORY "${WORK}/elsewhere" RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT code EQUAL 0 OR NOT out MATCHES "install_addon: installed and enabled")
    message(FATAL_ERROR "the install failed (exit ${code}):\n${out}")
endif()
execute_process(COMMAND "${BLENDER}" -b --python-exit-code 1 --python-expr
        "import addon_utils, sys; sys.exit(0 if addon_utils.check('charcoal_blender')[1] else 1)"
    WORKING_DIRECTORY "${WORK}/elsewhere" RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "the add-on is not enabled at the next start (exit ${code}):\n${out}")
endif()
message(STATUS "installed from ${WORK}/elsewhere and enabled at the next start")
