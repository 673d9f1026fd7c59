# Benchmarks: never run by ctest, and not in the default build (scripts/test.sh does not pay for them):
# `cmake --build build --target charcoal_benchmarks` builds them all, or one by name; the bench scripts
# build theirs. docs/performance.md says how to run them and what they print. charcoal_bench_composite
# stays in the default build: charcoal_tests runs it.

# The charcoal pass against a trivial fullscreen pass over the same G-buffer, its stages ablated, and the
# CPU time of record().
add_executable(charcoal_bench_pass EXCLUDE_FROM_ALL ablation.cpp bench_pass.cpp bench_scene.cpp record_timings.cpp)
charcoal_embed_shaders(charcoal_bench_pass trivial_pass.frag)
# The pass with one stage replaced at a time (CHARCOAL_BENCH_WITHOUT_* in shaders/charcoal.frag).
foreach(stage GBUFFER RANDOM_NOISE CONTRAST_NOISE GRAIN_NOISE TONE_CURVE PAPER OUTPUT_DECODE MARKS LINES)
    string(TOLOWER "${stage}" name)
    charcoal_embed_shader_variant(charcoal_bench_pass ${PROJECT_SOURCE_DIR}/shaders/charcoal.frag
        charcoal_without_${name} DEFINES CHARCOAL_BENCH_WITHOUT_${stage})
endforeach()
# Every stage replaced at once: what is left is the pass's own arithmetic and its output write.
charcoal_embed_shader_variant(charcoal_bench_pass ${PROJECT_SOURCE_DIR}/shaders/charcoal.frag
    charcoal_without_every_stage DEFINES CHARCOAL_BENCH_WITHOUT_GBUFFER CHARCOAL_BENCH_WITHOUT_RANDOM_NOISE
    CHARCOAL_BENCH_WITHOUT_CONTRAST_NOISE CHARCOAL_BENCH_WITHOUT_GRAIN_NOISE CHARCOAL_BENCH_WITHOUT_TONE_CURVE
    CHARCOAL_BENCH_WITHOUT_PAPER CHARCOAL_BENCH_WITHOUT_OUTPUT_DECODE CHARCOAL_BENCH_WITHOUT_MARKS
    CHARCOAL_BENCH_WITHOUT_LINES)
# The library's own charcoal.frag.h (the whole pass, for the ablation table's first row).
charcoal_embed_shaders(charcoal_bench_pass ${PROJECT_SOURCE_DIR}/shaders/charcoal.frag)
target_link_libraries(charcoal_bench_pass PRIVATE charcoal_raster charcoal_device)
set_target_properties(charcoal_bench_pass PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Composite vs the bare EXR-read + PNG-write floor on a 1080p sequence.
add_executable(charcoal_bench_composite bench_composite.cpp)
target_link_libraries(charcoal_bench_composite PRIVATE charcoal_frames charcoal_cli_common charcoal_settings)
target_compile_definitions(charcoal_bench_composite PRIVATE CHARCOAL_CLI_PATH="$<TARGET_FILE:charcoal_cli>")
add_dependencies(charcoal_bench_composite charcoal_cli)
set_target_properties(charcoal_bench_composite PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The grain's coherence under camera motion, tone change and distance, both grain models side by side.
add_executable(charcoal_bench_coherence EXCLUDE_FROM_ALL bench_coherence.cpp)
target_link_libraries(charcoal_bench_coherence PRIVATE charcoal_render charcoal_imagediff)
target_compile_definitions(charcoal_bench_coherence PRIVATE
    CHARCOAL_TEST_MESHES="${PROJECT_SOURCE_DIR}/tests/data/meshes")
set_target_properties(charcoal_bench_coherence PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The least a program that draws a picture does (one trivial pipeline, one draw, a readback, a PNG): the
# second floor bench/cold_start.sh times beside `charcoal devices`.
add_executable(charcoal_bench_draw_floor EXCLUDE_FROM_ALL draw_floor.cpp)
charcoal_embed_shaders(charcoal_bench_draw_floor draw_floor.frag)
target_link_libraries(charcoal_bench_draw_floor PRIVATE charcoal_device charcoal_io)
set_target_properties(charcoal_bench_draw_floor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Does the picture read as a drawing of its scene: edges, marks, figure and ground, the value structure,
# beside ImageMagick's and G'MIC's filters, on the Blender scenes of bench/scenes (bench/drawing.sh).
add_executable(charcoal_bench_drawing EXCLUDE_FROM_ALL bench_drawing.cpp)
target_link_libraries(charcoal_bench_drawing PRIVATE charcoal_frames charcoal_imagediff charcoal_io
    charcoal_settings)
target_compile_definitions(charcoal_bench_drawing PRIVATE CHARCOAL_CLI_PATH="$<TARGET_FILE:charcoal_cli>")
add_dependencies(charcoal_bench_drawing charcoal_cli)
set_target_properties(charcoal_bench_drawing PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every benchmark, for `cmake --build build --target charcoal_benchmarks`.
add_custom_target(charcoal_benchmarks DEPENDS charcoal_bench_pass charcoal_bench_composite charcoal_bench_coherence
    charcoal_bench_draw_floor charcoal_bench_drawing)
