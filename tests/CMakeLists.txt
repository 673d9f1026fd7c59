find_package(GTest REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED) # test_presets.cpp reads the preset files it checks
include(GoogleTest)

# GoogleTest's header, glm's and the standard library's parsed once per test executable instead of once per
# file (-DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON builds without, to check each file's includes).
set(charcoal_test_precompiled <gtest/gtest.h> <glm/glm.hpp> <algorithm> <cmath> <cstdio> <cstring> <filesystem>
    <fstream> <functional> <string> <vector>)

# What several test programs share, compiled once: running the CLI (cli_runner.cpp) and the EXR files the
# tests write (exr_test_files.cpp).
add_library(charcoal_test_cli STATIC cli_runner.cpp)
target_compile_definitions(charcoal_test_cli PRIVATE CHARCOAL_CLI_PATH="$<TARGET_FILE:charcoal_cli>")
target_link_libraries(charcoal_test_cli PUBLIC charcoal_settings)
add_dependencies(charcoal_test_cli charcoal_cli)
add_library(charcoal_test_exr_files STATIC exr_test_files.cpp)
target_include_directories(charcoal_test_exr_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(charcoal_test_exr_files PUBLIC charcoal_test_cli charcoal_render OpenEXR::OpenEXR
    charcoal_settings)

add_executable(charcoal_tests
    test_atomic_file.cpp
    engine_frame.cpp
    test_camera.cpp
    test_coherent_grain.cpp
    test_drawing_lines_and_marks.cpp
    test_drawing_tone.cpp
    test_determinism.cpp
    test_engine_dispatch.cpp
    test_engine_memory_allocator.cpp
    test_engine_max_extent.cpp
    test_engine_storage_reads.cpp
    test_engine_compute_gbuffer.cpp
    test_engine_command_buffers.cpp
    test_engine_frames.cpp
    test_engine_inputs.cpp
    test_engine_views.cpp
    test_depth_state.cpp
    test_engine_markers.cpp
    test_engine_rectangles.cpp
    test_hdr_output.cpp
    test_dynamic_paper.cpp
    test_pipeline_cache_file.cpp
    test_hdr10_output.cpp
    hdr_render.cpp
    test_engine_layers.cpp
    test_cli_render.cpp
    test_cli_usage.cpp
    test_exit_codes.cpp
    test_isolated_import.cpp
    test_mesh.cpp
    test_png.cpp
    test_apng.cpp
    test_look.cpp
    test_pass_math.cpp
    test_paper.cpp
    test_silhouettes.cpp
    test_abstraction.cpp
    test_medium.cpp
    reference_charcoal.cpp
    test_presets.cpp
    test_sweep_axes.cpp
    test_help_examples.cpp
    test_textures.cpp)
# The compute G-buffer an engine test writes (test_engine_compute_gbuffer.cpp).
charcoal_embed_shaders(charcoal_tests shaders/gradient_gbuffer.comp)
target_link_libraries(charcoal_tests PRIVATE charcoal_test_cli charcoal_render charcoal_imagediff charcoal_cli_common
    charcoal_commands
    nlohmann_json::nlohmann_json ZLIB::ZLIB GTest::gtest GTest::gtest_main)
if(CHARCOAL_BUILD_VIEWER)
    target_compile_definitions(charcoal_tests PRIVATE CHARCOAL_VIEWER_PATH="$<TARGET_FILE:charcoal_viewer>")
    add_dependencies(charcoal_tests charcoal_viewer)
endif()
if(TARGET charcoal_bench_composite)
    target_compile_definitions(charcoal_tests PRIVATE
        CHARCOAL_BENCH_COMPOSITE_PATH="$<TARGET_FILE:charcoal_bench_composite>")
    add_dependencies(charcoal_tests charcoal_bench_composite)
endif()
# CLI tests run the real executable, built before the tests.
target_compile_definitions(charcoal_tests PRIVATE CHARCOAL_CLI_PATH="$<TARGET_FILE:charcoal_cli>"
    CHARCOAL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(charcoal_tests charcoal_cli)
target_precompile_headers(charcoal_tests PRIVATE ${charcoal_test_precompiled})
set(charcoal_soak EngineFrames.HundredsOfCreateRecordDestroyCyclesLeakNothing)
gtest_discover_tests(charcoal_tests DISCOVERY_TIMEOUT 60 TEST_FILTER -${charcoal_soak}
    PROPERTIES ENVIRONMENT "CHARCOAL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# The leak soak (300 Context lifetimes, a minute on 2 cores) is the extended suite's.
add_test(NAME ${charcoal_soak} COMMAND charcoal_tests --gtest_filter=${charcoal_soak})
set_tests_properties(${charcoal_soak} PROPERTIES LABELS extended TIMEOUT 600)

# --- EXR G-buffers: charcoal composite and charcoal gbuffer (docs/gbuffer.md "EXR files", docs/composite.md) ----
add_executable(charcoal_composite_tests
    test_camera_track.cpp
    test_colour_space.cpp
    test_composite_blender.cpp
    test_composite_cli.cpp
    test_composite_dynamic_paper.cpp
    test_composite_gpu.cpp
    test_display_view.cpp
    test_exr_inputs.cpp
    test_exr_profiles.cpp
    test_exr_profile_table.cpp
    test_figure_ground.cpp
    test_frame_sequence.cpp
    test_hostile_headers.cpp
    test_ink_layer.cpp
    test_no_data_loss.cpp
    test_surface_position.cpp)
target_link_libraries(charcoal_composite_tests PRIVATE charcoal_test_exr_files charcoal_frames GTest::gtest
    GTest::gtest_main)
# tests/data holds files written by other programs (tests/data/blender: a Cycles multilayer render).
target_compile_definitions(charcoal_composite_tests PRIVATE CHARCOAL_CLI_PATH="$<TARGET_FILE:charcoal_cli>"
    CHARCOAL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(charcoal_composite_tests charcoal_cli)
target_precompile_headers(charcoal_composite_tests PRIVATE ${charcoal_test_precompiled})
gtest_discover_tests(charcoal_composite_tests DISCOVERY_TIMEOUT 60)

# --- charcoal diff, FLIP and golden images (docs/image-tests.md, docs/determinism.md) ---------------------
# The project's own golden, through the same charcoal_add_image_test users get. The tolerance was chosen
# by measurement (docs/determinism.md): two renders on one machine are bit-identical, and the weakest
# one-step Params change still puts 12 % of the pixels over 0.006 (1.5 steps of 8 bits); 1 % allowed.
include(CharcoalImageTest)
set(CHARCOAL_GOLDEN_FAIL 0.006)
set(CHARCOAL_GOLDEN_FAIL_PERCENT 1)
# The classic grain against the golden made before the coherent grain existed (bit for bit on one machine;
# one sample per pixel, as then), and the coherent default (4 samples) against its own.
charcoal_add_image_test(NAME golden_bunny_256
    COMMAND charcoal render /usr/share/glmark2/models/bunny.obj -o ${OUT} --size 256x256 --grain classic --samples 1 --validate
    GOLDEN goldens/bunny_256.png
    FAIL ${CHARCOAL_GOLDEN_FAIL} FAIL_PERCENT ${CHARCOAL_GOLDEN_FAIL_PERCENT})
charcoal_add_image_test(NAME golden_bunny_256_coherent
    COMMAND charcoal render /usr/share/glmark2/models/bunny.obj -o ${OUT} --size 256x256 --validate
    GOLDEN goldens/bunny_256_coherent.png
    FAIL ${CHARCOAL_GOLDEN_FAIL} FAIL_PERCENT ${CHARCOAL_GOLDEN_FAIL_PERCENT})
# Tone abstraction off is the coherent drawing as it was before the abstraction existed.
charcoal_add_image_test(NAME golden_bunny_256_coherent_unabstracted
    COMMAND charcoal render /usr/share/glmark2/models/bunny.obj -o ${OUT} --size 256x256 --abstraction 0 --validate
    GOLDEN goldens/bunny_256_coherent_unabstracted.png
    FAIL ${CHARCOAL_GOLDEN_FAIL} FAIL_PERCENT ${CHARCOAL_GOLDEN_FAIL_PERCENT})

# Known-answer pairs, FLIP, the CLI's exit codes; two runs agree, every one-step Params change fails the
# golden, idiff agrees with charcoal diff.
add_executable(charcoal_imagediff_tests
    image_test_helpers.cpp
    test_diff_cli.cpp
    test_flip.cpp
    test_golden.cpp
    test_idiff_agreement.cpp
    test_imagediff.cpp)
target_link_libraries(charcoal_imagediff_tests PRIVATE charcoal_test_cli charcoal_imagediff OpenEXR::OpenEXR PNG::PNG
    GTest::gtest GTest::gtest_main)
target_compile_definitions(charcoal_imagediff_tests PRIVATE
    CHARCOAL_CLI_PATH="$<TARGET_FILE:charcoal_cli>"
    CHARCOAL_GOLDEN_CLASSIC="${CMAKE_CURRENT_SOURCE_DIR}/goldens/bunny_256.png"
    CHARCOAL_GOLDEN_COHERENT="${CMAKE_CURRENT_SOURCE_DIR}/goldens/bunny_256_coherent.png"
    CHARCOAL_GOLDEN_FAIL="${CHARCOAL_GOLDEN_FAIL}"
    CHARCOAL_GOLDEN_FAIL_PERCENT="${CHARCOAL_GOLDEN_FAIL_PERCENT}")
add_dependencies(charcoal_imagediff_tests charcoal_cli)
target_precompile_headers(charcoal_imagediff_tests PRIVATE ${charcoal_test_precompiled})
gtest_discover_tests(charcoal_imagediff_tests DISCOVERY_TIMEOUT 60 TEST_FILTER -EveryParamsField/*)
# That the goldens fail on a one-step change of every parameter (66 renders): the extended suite's.
gtest_discover_tests(charcoal_imagediff_tests DISCOVERY_TIMEOUT 60 TEST_FILTER EveryParamsField/*
    PROPERTIES LABELS extended)

# The marks' calibration curve (shaders/shared/marks_curve.h) is the shader's: on the drawing benchmark's
# flat quad the strokes lay the darkness they are asked for, within 0.015, from 0.4 to 0.85 (docs/drawing.md,
# "Marks with a direction"). The benchmark is the extended suite's to build (scripts/test-extended.sh).
if(CHARCOAL_BUILD_BENCHMARKS)
    add_test(NAME marks_curve_holds
        COMMAND charcoal_bench_drawing --scenes ${CMAKE_CURRENT_BINARY_DIR} --marks-curve --check
                --out ${CMAKE_CURRENT_BINARY_DIR}/marks-curve)
    set_tests_properties(marks_curve_holds PROPERTIES TIMEOUT 300 LABELS extended)
endif()

# charcoal_add_image_test from the installed package, in a project of its own (tests/consumer).
add_test(NAME consumer_package
    COMMAND ${CMAKE_COMMAND} -DMAIN_BUILD=${PROJECT_BINARY_DIR} -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
            -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/goldens/bunny_256_coherent.png -DMODEL=/usr/share/glmark2/models/bunny.obj
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-package "-DGENERATOR=${CMAKE_GENERATOR}"
            -DCTEST=${CMAKE_CTEST_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer_package PROPERTIES TIMEOUT 600 LABELS extended)

# The installed package from outside: the engine sample on goldens, find_package, pkg-config, add_subdirectory.
add_subdirectory(integration)

# --- charcoal_viewer (docs/viewer.md) ---------------------------------------------------------------------
if(CHARCOAL_BUILD_VIEWER)
    # The key and mouse mapping, without a window.
    add_executable(charcoal_viewer_tests test_viewer_controls.cpp
        ${PROJECT_SOURCE_DIR}/tools/viewer/controls.cpp ${PROJECT_SOURCE_DIR}/tools/viewer/command_line.cpp)
    target_include_directories(charcoal_viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/viewer)
    target_compile_definitions(charcoal_viewer_tests PRIVATE CHARCOAL_CLI_PATH="$<TARGET_FILE:charcoal_cli>")
    target_link_libraries(charcoal_viewer_tests PRIVATE charcoal_test_cli charcoal_cli_common charcoal_raster glfw
        GTest::gtest GTest::gtest_main)
    target_precompile_headers(charcoal_viewer_tests PRIVATE ${charcoal_test_precompiled})
    gtest_discover_tests(charcoal_viewer_tests TEST_PREFIX viewer_controls. DISCOVERY_TIMEOUT 60)

    # The viewer in a window under validation (xvfb-run, tests/window_command.cmake), its last frame read back
    # from the swapchain image and compared with `charcoal render` of the same view. Both draw the same
    # G-buffer pass and Params, and were bit-identical when measured (lavapipe: max error 0 at 256x256 and
    # after the resize at 320x200), so FAIL allows no pixel off by more than one 8-bit step; any smaller
    # difference is reported as a WARNING.
    set(viewer_test -DVIEWER=$<TARGET_FILE:charcoal_viewer> -DCHARCOAL=$<TARGET_FILE:charcoal_cli>
        -DMODEL=/usr/share/glmark2/models/bunny.obj -DFAIL=0.004 -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_viewer_test.cmake)
    add_test(NAME viewer_screenshot
        COMMAND ${CMAKE_COMMAND} -DSIZE=256x256 -DFRAMES=5 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer-screenshot
                ${viewer_test})
    # Resized after frame 2 (glfwSetWindowSize, as a user's drag): the swapchain and G-buffer are recreated,
    # the Context is not, and the last frame must be render's at the new size and aspect.
    add_test(NAME viewer_resize
        COMMAND ${CMAKE_COMMAND} -DSIZE=256x256 -DFRAMES=6 -DRESIZE_AT=2,320x200
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer-resize ${viewer_test})
    # The page following the camera (--dynamic-paper), close up so the page is magnified: as render draws it.
    add_test(NAME viewer_dynamic_paper
        COMMAND ${CMAKE_COMMAND} -DSIZE=256x256 -DFRAMES=3 -DEXTRA=--dynamic-paper,--distance,2.2
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer-dynamic-paper ${viewer_test})
    # The same for an EXR whose camera is rolled: its page follows the file's camera as composite's does.
    add_test(NAME viewer_dynamic_paper_exr
        COMMAND ${CMAKE_COMMAND} -DSIZE=256x256 -DFRAMES=3 -DEXTRA=--dynamic-paper -DGBUFFER=--distance,2.2,--roll,20
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer-dynamic-paper-exr ${viewer_test})
    # The panel, by scripted input, on EXR G-buffers (tests/viewer/run_viewer_panel_test.cmake): the Blender
    # fixture with three parameters changed, and a sequence scrubbed to its third frame; each drawing must
    # equal charcoal composite's with those parameters, its copied command line's and its preset's, bit for bit.
    foreach(mode blender sequence)
        add_test(NAME viewer_panel_${mode}
            COMMAND ${CMAKE_COMMAND} -DVIEWER=$<TARGET_FILE:charcoal_viewer> -DCHARCOAL=$<TARGET_FILE:charcoal_cli>
                    -DMODE=${mode} -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
                    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer-panel-${mode}
                    -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_viewer_panel_test.cmake)
    endforeach()
    # Scripts refused before the window opens, steps the panel refuses failing the run, a small window's
    # panel scrolled, an unreadable frame scrubbed past (tests/viewer/run_viewer_script_checks.cmake).
    add_test(NAME viewer_script_checks
        COMMAND ${CMAKE_COMMAND} -DVIEWER=$<TARGET_FILE:charcoal_viewer> -DCHARCOAL=$<TARGET_FILE:charcoal_cli>
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer-script-checks
                -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_viewer_script_checks.cmake)
    # The panel beside a 1080p picture in the default window, none of it over the picture
    # (tests/viewer/run_viewer_panel_room_test.cmake; oiiotool cuts the window's screenshot).
    find_program(CHARCOAL_OIIOTOOL oiiotool)
    if(CHARCOAL_OIIOTOOL)
        add_test(NAME viewer_panel_beside_1080p
            COMMAND ${CMAKE_COMMAND} -DVIEWER=$<TARGET_FILE:charcoal_viewer> -DCHARCOAL=$<TARGET_FILE:charcoal_cli>
                    -DOIIOTOOL=${CHARCOAL_OIIOTOOL} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer-panel-beside
                    -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_viewer_panel_room_test.cmake)
    else()
        message(STATUS "oiiotool not found: viewer_panel_beside_1080p is not added (scripts/install-deps.sh "
                       "installs openimageio-tools)")
        add_test(NAME viewer_panel_beside_1080p COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: no oiiotool")
    endif()
    # One X server at a time: parallel `xvfb-run -a` can pick the same display number.
    set_tests_properties(viewer_screenshot viewer_resize viewer_dynamic_paper viewer_dynamic_paper_exr
        viewer_panel_blender viewer_panel_sequence viewer_script_checks viewer_panel_beside_1080p PROPERTIES
        SKIP_REGULAR_EXPRESSION "SKIPPED: " RESOURCE_LOCK xvfb TIMEOUT 120 LABELS viewer)
    # The script checks open the window five times (13 s, the slowest of scripts/test.sh's tests, in series
    # with the other windows under the xvfb lock): the extended suite's, which CI runs too, so the main suite
    # keeps to its 8 minutes on 2 cores.
    set_tests_properties(viewer_script_checks PROPERTIES LABELS "viewer;extended")
endif()

# --- the documentation's commands (tests/docs) --------------------------------------------------------------
# Every ```sh block of README.md and docs/*.md, run as written in a scratch copy of the clone's root
# (docs/doc_sandbox.h); each must exit 0 and write only under out/ or /tmp. One process, so a page's blocks run
# in its order; the viewer's blocks open windows under xvfb-run, hence the lock.
# Its tests are all the extended suite's (label extended): not built by default, so scripts/test.sh does not
# pay for it; scripts/test-extended.sh builds it (`cmake --build build --target charcoal_docs_tests`).
add_executable(charcoal_docs_tests EXCLUDE_FROM_ALL docs/test_doc_commands.cpp docs/doc_blocks.cpp
    docs/doc_sandbox.cpp docs/test_doc_code.cpp docs/doc_code.cpp)
target_precompile_headers(charcoal_docs_tests PRIVATE ${charcoal_test_precompiled})
target_include_directories(charcoal_docs_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(charcoal_docs_tests PRIVATE charcoal_test_exr_files charcoal_render OpenEXR::OpenEXR
    assimp::assimp GTest::gtest GTest::gtest_main)
target_compile_definitions(charcoal_docs_tests PRIVATE CHARCOAL_CLI_PATH="$<TARGET_FILE:charcoal_cli>"
    CHARCOAL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data" CHARCOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CHARCOAL_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(charcoal_docs_tests charcoal_cli)
if(CHARCOAL_BUILD_PYTHON) # docs/python.md's blocks run with the module
    target_compile_definitions(charcoal_docs_tests PRIVATE CHARCOAL_PYTHON_PATH="${CHARCOAL_PYTHON}")
    add_dependencies(charcoal_docs_tests charcoal_python)
endif()
foreach(target charcoal_viewer charcoal_bench_coherence)
    if(TARGET ${target})
        add_dependencies(charcoal_docs_tests ${target})
    endif()
endforeach()
# The code blocks of README.md and docs/integration.md (tests/docs/doc_code.h): compiled with the project's
# compiler and warning flags against the public headers, the sample's headers and the preludes of tests/docs.
target_compile_definitions(charcoal_docs_tests PRIVATE
    CHARCOAL_DOC_CXX="${CMAKE_CXX_COMPILER}"
    # Lists joined with '|': a ';' would split the definition itself.
    CHARCOAL_DOC_FLAGS="$<JOIN:$<TARGET_PROPERTY:charcoal_settings,INTERFACE_COMPILE_OPTIONS>,|>"
    CHARCOAL_DOC_INCLUDES="${PROJECT_SOURCE_DIR}/include|${CMAKE_CURRENT_SOURCE_DIR}/docs|${PROJECT_SOURCE_DIR}/samples/engine_integration/src|$<JOIN:$<TARGET_PROPERTY:Vulkan::Headers,INTERFACE_INCLUDE_DIRECTORIES>,|>|$<JOIN:$<TARGET_PROPERTY:glm::glm,INTERFACE_INCLUDE_DIRECTORIES>,|>")
# In three processes by page, each page's blocks in order within one (the pages do not share files), so
# ctest runs them side by side: the README and the viewer's page, which open windows, hold the lock.
set(doc_block "Pages/DocCommands.RunsAsWritten")
set(doc_heavy "${doc_block}/docs_composite_md_*:${doc_block}/docs_grain_md_*")
set(doc_windows "${doc_block}/README_md_*:${doc_block}/docs_viewer_md_*")
add_test(NAME doc_commands COMMAND charcoal_docs_tests "--gtest_filter=DocBlocks.*:DocSandboxRunner.*:${doc_windows}")
set_tests_properties(doc_commands PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 900 LABELS "docs;extended"
    ENVIRONMENT CHARCOAL_DOC_SCRATCH=doc-commands)
add_test(NAME doc_commands_composite_and_grain COMMAND charcoal_docs_tests "--gtest_filter=${doc_heavy}")
set_tests_properties(doc_commands_composite_and_grain PROPERTIES TIMEOUT 900 LABELS "docs;extended"
    ENVIRONMENT CHARCOAL_DOC_SCRATCH=doc-commands-composite-and-grain)
add_test(NAME doc_commands_other_pages COMMAND charcoal_docs_tests
    "--gtest_filter=${doc_block}/*-${doc_heavy}:${doc_windows}")
set_tests_properties(doc_commands_other_pages PROPERTIES TIMEOUT 900 LABELS "docs;extended"
    ENVIRONMENT CHARCOAL_DOC_SCRATCH=doc-commands-other-pages)
add_test(NAME doc_code_compiles COMMAND charcoal_docs_tests --gtest_filter=DocCode.*)
set_tests_properties(doc_code_compiles PROPERTIES TIMEOUT 300 LABELS "docs;extended")

# --- the library's boundary (docs/architecture.md) ---------------------------------------------------------
# An engine linking charcoal::charcoal alone gets no loader, no dlopen, no environment reads.
add_executable(charcoal_boundary_probe library_boundary_probe.cpp)
target_link_libraries(charcoal_boundary_probe PRIVATE charcoal::charcoal)
find_program(CHARCOAL_NM nm REQUIRED)
find_program(CHARCOAL_LDD ldd REQUIRED)
add_test(NAME library_boundary
    COMMAND ${CMAKE_COMMAND} -DNM=${CHARCOAL_NM} -DLDD=${CHARCOAL_LDD} -DARCHIVE=$<TARGET_FILE:charcoal>
            -DPROBE=$<TARGET_FILE:charcoal_boundary_probe> -P ${CMAKE_CURRENT_SOURCE_DIR}/library_boundary.cmake)

# The plain recipe, `cmake -S . -B b && cmake --build b`, with the default generator (Make): the library
# alone, configured and built from scratch in a scratch directory.
add_test(NAME default_generator_build
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/default-generator
            -P ${CMAKE_CURRENT_SOURCE_DIR}/default_generator_build.cmake)
set_tests_properties(default_generator_build PROPERTIES TIMEOUT 600 LABELS extended)

# --- hostile inputs: crashes, hangs and memory from tiny files (docs/robustness.md) -------------------------
add_test(NAME mesh_reproducers
    COMMAND ${CMAKE_COMMAND} -DCHARCOAL=$<TARGET_FILE:charcoal_cli>
            -DREPRODUCERS=${CMAKE_CURRENT_SOURCE_DIR}/data/meshes/reproducers
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mesh-reproducers -P ${CMAKE_CURRENT_SOURCE_DIR}/mesh_reproducers.cmake)
# The extended suite's, and the sanitizer job's (scripts/sanitize.sh).
set_tests_properties(mesh_reproducers PROPERTIES TIMEOUT 120 LABELS "robustness;extended")

# --- the sanitizer job's helper (scripts/sanitize.sh): keeps dlopen'ed modules for LeakSanitizer's reports --
if(CHARCOAL_SANITIZE)
    add_library(charcoal_no_dlclose SHARED support/no_dlclose.cpp)
endif()

# --- the farm on Dask (docs/farm.md): a real dask-scheduler and two dask-worker processes on loopback ------
# Debian's python3-distributed is installed for /usr/bin/python3 (scripts/install-deps.sh), not for any
# other interpreter on PATH: the one the Python module is built for (CHARCOAL_PYTHON), which the workers of
# --via module import.
if(CHARCOAL_BUILD_PYTHON)
    add_test(NAME farm_dask
        COMMAND ${CHARCOAL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/farm/test_dask_farm.py
                $<TARGET_FILE:charcoal_cli> ${PROJECT_SOURCE_DIR}/tools/farm/charcoal_dask.py
                ${CMAKE_CURRENT_BINARY_DIR}/farm-dask)
    set_tests_properties(farm_dask PROPERTIES TIMEOUT 300 LABELS extended
        ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()

# --- the Python module (docs/python.md), under pytest with Debian's Python -----------------------------------
if(CHARCOAL_BUILD_PYTHON)
    add_test(NAME python_module
        COMMAND ${CHARCOAL_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
                --basetemp=${CMAKE_CURRENT_BINARY_DIR}/python-module)
    set_tests_properties(python_module PROPERTIES TIMEOUT 180 ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CHARCOAL_CLI=$<TARGET_FILE:charcoal_cli>;CHARCOAL_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data;CHARCOAL_VALIDATE=1;PYTHONDONTWRITEBYTECODE=1")
    # docs/python.md's `pip install .` into a venv: a build of the module from scratch, some five minutes.
    add_test(NAME python_pip_install
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install.sh ${CHARCOAL_PYTHON} ${PROJECT_SOURCE_DIR}
                $<TARGET_FILE:charcoal_cli> ${CMAKE_CURRENT_BINARY_DIR}/python-pip-install)
    set_tests_properties(python_pip_install PROPERTIES TIMEOUT 900 LABELS extended)
endif()

# --- the Blender add-on (docs/blender.md), in a real headless Blender 3.4 (Debian's blender) --------------
find_program(CHARCOAL_BLENDER blender)
if(CHARCOAL_BLENDER)
    add_test(NAME blender_addon
        COMMAND ${CHARCOAL_BLENDER} -b --factory-startup --python-exit-code 1
                --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/test_blender_addon.py
                -- $<TARGET_FILE:charcoal_cli> ${PROJECT_SOURCE_DIR}/tools/blender
                ${CMAKE_CURRENT_BINARY_DIR}/blender-addon)
    set_tests_properties(blender_addon PROPERTIES TIMEOUT 300)
    add_test(NAME blender_addon_install
        COMMAND ${CMAKE_COMMAND} -DBLENDER=${CHARCOAL_BLENDER}
                -DSCRIPT=${PROJECT_SOURCE_DIR}/tools/blender/install_addon.py
                -DWORK=${CMAKE_CURRENT_BINARY_DIR}/blender-addon-install
                -P ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_install_addon.cmake)
    # The install into a fresh Blender profile (a second Blender start-up after blender_addon's): the extended
    # suite's, as viewer_script_checks is.
    set_tests_properties(blender_addon_install PROPERTIES TIMEOUT 120 LABELS extended)
    # The camera track of frames rendered without the add-on (tools/blender/write_camera_track.py), written
    # by a second Blender from a saved .blend: three Blender start-ups, so the extended suite's too.
    add_test(NAME blender_camera_track
        COMMAND ${CHARCOAL_BLENDER} -b --factory-startup --python-exit-code 1
                --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/test_camera_track.py
                -- ${PROJECT_SOURCE_DIR}/tools/blender ${CMAKE_CURRENT_BINARY_DIR}/blender-camera-track)
    set_tests_properties(blender_camera_track PROPERTIES TIMEOUT 180 LABELS extended)
else()
    message(STATUS "blender not found: the blender_addon test is not added (scripts/install-deps.sh installs it)")
endif()
