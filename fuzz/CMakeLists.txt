# libFuzzer targets (docs/robustness.md "Fuzzing"): built with clang when CHARCOAL_FUZZ is on, together with
# CHARCOAL_SANITIZE, so every target runs under AddressSanitizer and UndefinedBehaviorSanitizer:
#   CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCHARCOAL_SANITIZE=ON -DCHARCOAL_FUZZ=ON
# ctest -L fuzz runs each target for CHARCOAL_FUZZ_RUNS executions from its seeds and replays the inputs
# of fuzz/regressions/<target>.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CHARCOAL_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
if(NOT CHARCOAL_SANITIZE)
    message(FATAL_ERROR "CHARCOAL_FUZZ needs CHARCOAL_SANITIZE=ON: a fuzzer without sanitizers misses most bugs")
endif()
set(CHARCOAL_FUZZ_RUNS 2000 CACHE STRING "Executions per fuzz target in ctest's bounded run")

# Coverage feedback for libFuzzer in everything of ours the targets reach; UB is fatal, so a report is a
# crash libFuzzer keeps the input of.
target_compile_options(charcoal_settings INTERFACE -fsanitize=fuzzer-no-link -fno-sanitize-recover=all)
target_link_options(charcoal_settings INTERFACE -fno-sanitize-recover=all)

add_library(charcoal_fuzz_input STATIC input_file.cpp)
target_link_libraries(charcoal_fuzz_input PUBLIC charcoal_settings)

# charcoal_add_fuzzer(NAME LIBRARIES libs... SEEDS dirs... MAX_LEN bytes [RUNS n: instead of CHARCOAL_FUZZ_RUNS]
#                     [DICT file: libFuzzer's -dict, tokens it splices into the inputs])
function(charcoal_add_fuzzer name)
    cmake_parse_arguments(FUZZ "" "MAX_LEN;RUNS;DICT" "LIBRARIES;SEEDS" ${ARGN})
    if(NOT FUZZ_RUNS)
        set(FUZZ_RUNS ${CHARCOAL_FUZZ_RUNS})
    endif()
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE charcoal_fuzz_input charcoal_settings ${FUZZ_LIBRARIES})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_test(NAME ${name}
        COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}> "-DSEEDS=${FUZZ_SEEDS}"
                -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} -DRUNS=${FUZZ_RUNS}
                -DMAX_LEN=${FUZZ_MAX_LEN} -DDICT=${FUZZ_DICT} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}-run
                -DSUPPRESSIONS=${PROJECT_SOURCE_DIR}/tests/lsan.supp
                -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
    set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 900)
endfunction()

set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
charcoal_add_fuzzer(fuzz_exr_gbuffer LIBRARIES charcoal_exr MAX_LEN 4096 SEEDS ${seeds}/exr_gbuffer)
charcoal_add_fuzzer(fuzz_diff_image LIBRARIES charcoal_imagediff MAX_LEN 4096 SEEDS ${seeds}/diff_image)
charcoal_add_fuzzer(fuzz_frame_sequence LIBRARIES charcoal_frames MAX_LEN 256 SEEDS ${seeds}/frame_sequence)
# The JSON readers: tracks and presets, with the dictionary that reaches the depth bound (64) in a few
# tokens; MAX_LEN past it, so the fuzzer can nest deeper than any file we read.
set(json_dict ${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/json.dict)
charcoal_add_fuzzer(fuzz_camera_track LIBRARIES charcoal_exr MAX_LEN 4096 SEEDS ${seeds}/camera_track
    DICT ${json_dict})
charcoal_add_fuzzer(fuzz_preset LIBRARIES charcoal_cli_common MAX_LEN 4096 SEEDS ${seeds}/preset DICT ${json_dict})
# Seeds: tests/data/meshes' spheres and small files of the other formats, each behind its selector byte.
# Every execution forks the importer (36 ms measured under ASan): a quarter of the runs keeps ctest short.
charcoal_add_fuzzer(fuzz_mesh_import LIBRARIES charcoal_raster MAX_LEN 16384 SEEDS ${seeds}/mesh_import RUNS 500)
charcoal_add_fuzzer(fuzz_mesh_result LIBRARIES charcoal_raster MAX_LEN 4096 SEEDS ${seeds}/mesh_result)
