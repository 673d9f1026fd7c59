# Benchmarks: built, never run by ctest (docs/performance.md says how to run them and what they print).

# The charcoal pass against a trivial fullscreen pass over the same G-buffer.
add_executable(charcoal_bench_pass bench_pass.cpp)
charcoal_embed_shaders(charcoal_bench_pass trivial_pass.frag ${PROJECT_SOURCE_DIR}/shaders/fullscreen.vert)
target_link_libraries(charcoal_bench_pass PRIVATE charcoal_raster charcoal_device)
set_target_properties(charcoal_bench_pass PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Composite vs the bare EXR-read + PNG-write floor on a 1080p sequence.
add_executable(charcoal_bench_composite bench_composite.cpp)
target_link_libraries(charcoal_bench_composite PRIVATE charcoal_frames charcoal_settings)
target_compile_definitions(charcoal_bench_composite PRIVATE CHARCOAL_CLI_PATH="$<TARGET_FILE:charcoal_cli>")
add_dependencies(charcoal_bench_composite charcoal_cli)
set_target_properties(charcoal_bench_composite PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
