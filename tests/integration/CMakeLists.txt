# The public surface proven from outside (docs/integration.md). The main build is installed into a scratch
# prefix; projects that know charcoal only through that prefix are built in fresh trees: the engine sample
# (samples/engine_integration), rendering goldens under validation with zero messages; the dozen-line
# find_package consumer; a pkg-config build that also compiles each public header on its own. A last project
# add_subdirectory()s the source tree. Run them alone with `ctest -L integration`.
set(work "${CMAKE_CURRENT_BINARY_DIR}")
set(prefix "${work}/prefix")
set(step -P "${CMAKE_CURRENT_SOURCE_DIR}/run_step.cmake")
set(sample_build "${work}/engine-sample")
set(sample "${sample_build}/charcoal_engine_sample")

add_test(NAME integration_install
    COMMAND ${CMAKE_COMMAND} -DSTEP=install -DMAIN_BUILD=${PROJECT_BINARY_DIR} -DPREFIX=${prefix} ${step})
set_tests_properties(integration_install PROPERTIES FIXTURES_SETUP charcoal_installed)

add_test(NAME integration_sample_build
    COMMAND ${CMAKE_COMMAND} -DSTEP=build -DSOURCE=${PROJECT_SOURCE_DIR}/samples/engine_integration
            -DBINARY=${sample_build} "-DGENERATOR=${CMAKE_GENERATOR}" -DPREFIX=${prefix} ${step})
set_tests_properties(integration_sample_build PROPERTIES FIXTURES_REQUIRED charcoal_installed
    FIXTURES_SETUP engine_sample)

add_test(NAME integration_find_package
    COMMAND ${CMAKE_COMMAND} -DSTEP=build -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/find_package
            -DBINARY=${work}/find-package "-DGENERATOR=${CMAKE_GENERATOR}" -DPREFIX=${prefix} -DRUN=my_engine
            ${step})
set_tests_properties(integration_find_package PROPERTIES FIXTURES_REQUIRED charcoal_installed)

# The C interface from a C program that includes only charcoal/charcoal_c.h, under validation.
add_test(NAME integration_c_api
    COMMAND ${CMAKE_COMMAND} -DSTEP=build -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/c_api
            -DBINARY=${work}/c-api "-DGENERATOR=${CMAKE_GENERATOR}" -DPREFIX=${prefix} -DRUN=c_consumer ${step})
set_tests_properties(integration_c_api PROPERTIES FIXTURES_REQUIRED charcoal_installed)

find_program(CHARCOAL_PKG_CONFIG pkg-config)
# The C compiler of the C pkg-config build: the project enables only C++, so it is found by name.
find_program(CHARCOAL_C_COMPILER NAMES cc gcc clang)
if(CHARCOAL_PKG_CONFIG)
    set(c_build)
    if(CHARCOAL_C_COMPILER)
        set(c_build -DCC=${CHARCOAL_C_COMPILER} -DC_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/c_api/main.c)
    endif()
    add_test(NAME integration_pkg_config
        COMMAND ${CMAKE_COMMAND} -DSTEP=pkg-config -DPREFIX=${prefix} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                -DPKG_CONFIG=${CHARCOAL_PKG_CONFIG} -DCXX=${CMAKE_CXX_COMPILER} ${c_build}
                -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/find_package/main.cpp -DBINARY=${work}/pkg-config ${step})
    set_tests_properties(integration_pkg_config PROPERTIES FIXTURES_REQUIRED charcoal_installed)
endif()

add_test(NAME integration_add_subdirectory
    COMMAND ${CMAKE_COMMAND} -DSTEP=build -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory
            -DBINARY=${work}/add-subdirectory "-DGENERATOR=${CMAKE_GENERATOR}" -DRUN=my_engine
            -DCONFIGURE_ARGS=-DCHARCOAL_SOURCE_DIR=${PROJECT_SOURCE_DIR} ${step})

# The engine sample's frames, compared with goldens by charcoal diff with the project's golden tolerance.
# Library barriers, caller barriers and descriptor sets (no push descriptors) must all draw the same frame.
include(CharcoalImageTest)
if(NOT DEFINED CHARCOAL_GOLDEN_FAIL)
    set(CHARCOAL_GOLDEN_FAIL 0.006)
    set(CHARCOAL_GOLDEN_FAIL_PERCENT 1)
endif()
set(sample_run ${sample} --size 256x256 --frames 3 --validate --output)
# The classic grain against the goldens made before the coherent one existed (bit for bit on one machine).
set(classic --grain classic)
charcoal_add_image_test(NAME engine_sample_golden COMMAND ${sample_run} ${OUT} ${classic}
    GOLDEN ../goldens/engine_sample_256.png FAIL ${CHARCOAL_GOLDEN_FAIL} FAIL_PERCENT ${CHARCOAL_GOLDEN_FAIL_PERCENT})
charcoal_add_image_test(NAME engine_sample_caller_barriers COMMAND ${sample_run} ${OUT} --caller-barriers ${classic}
    GOLDEN ../goldens/engine_sample_256.png FAIL ${CHARCOAL_GOLDEN_FAIL} FAIL_PERCENT ${CHARCOAL_GOLDEN_FAIL_PERCENT})
charcoal_add_image_test(NAME engine_sample_descriptor_sets COMMAND ${sample_run} ${OUT} --no-push-descriptors ${classic}
    GOLDEN ../goldens/engine_sample_256.png FAIL ${CHARCOAL_GOLDEN_FAIL} FAIL_PERCENT ${CHARCOAL_GOLDEN_FAIL_PERCENT})
# charcoal lighting the view-space octahedral normals itself, through worldToView.
charcoal_add_image_test(NAME engine_sample_pass_lighting COMMAND ${sample_run} ${OUT} --pass-lighting ${classic}
    GOLDEN ../goldens/engine_sample_pass_lighting_256.png
    FAIL ${CHARCOAL_GOLDEN_FAIL} FAIL_PERCENT ${CHARCOAL_GOLDEN_FAIL_PERCENT})
# The default, coherent grain, in both barrier modes against one golden.
charcoal_add_image_test(NAME engine_sample_coherent COMMAND ${sample_run} ${OUT}
    GOLDEN ../goldens/engine_sample_coherent_256.png FAIL ${CHARCOAL_GOLDEN_FAIL} FAIL_PERCENT ${CHARCOAL_GOLDEN_FAIL_PERCENT})
charcoal_add_image_test(NAME engine_sample_coherent_caller_barriers COMMAND ${sample_run} ${OUT} --caller-barriers
    GOLDEN ../goldens/engine_sample_coherent_256.png FAIL ${CHARCOAL_GOLDEN_FAIL} FAIL_PERCENT ${CHARCOAL_GOLDEN_FAIL_PERCENT})
set_tests_properties(engine_sample_golden engine_sample_caller_barriers engine_sample_descriptor_sets
    engine_sample_pass_lighting engine_sample_coherent engine_sample_coherent_caller_barriers
    PROPERTIES FIXTURES_REQUIRED engine_sample)

# The swapchain path under a virtual X server: exit status 0, frames presented, no validation message.
add_test(NAME engine_sample_window
    COMMAND ${CMAKE_COMMAND} -DSTEP=window -DPROGRAM=${sample}
            "-DARGS=--window --validate --frames 5 --size 320x240 --caller-barriers" ${step})
set_tests_properties(engine_sample_window PROPERTIES FIXTURES_REQUIRED engine_sample
    SKIP_REGULAR_EXPRESSION "SKIPPED: " RESOURCE_LOCK xvfb) # one `xvfb-run -a` at a time (tests/CMakeLists.txt)

set_tests_properties(integration_install integration_sample_build integration_find_package
    integration_c_api engine_sample_golden engine_sample_caller_barriers engine_sample_descriptor_sets
    engine_sample_pass_lighting engine_sample_coherent engine_sample_coherent_caller_barriers engine_sample_window
    PROPERTIES LABELS integration TIMEOUT 300)
# Builds from outside that compile the library again (scripts/test-extended.sh runs them; CI runs both suites).
set_tests_properties(integration_add_subdirectory PROPERTIES LABELS "integration;extended" TIMEOUT 300)
if(CHARCOAL_PKG_CONFIG)
    set_tests_properties(integration_pkg_config PROPERTIES LABELS "integration;extended" TIMEOUT 300)
endif()
