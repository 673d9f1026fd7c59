#!/usr/bin/env bash
# The sanitizer job of .ci/run (docs/robustness.md): one clang build with AddressSanitizer and
# UndefinedBehaviorSanitizer (CHARCOAL_SANITIZE) and the libFuzzer targets (CHARCOAL_FUZZ) in build-asan,
# then the CPU-side tests, a few GPU tests (validation layers on, as always) and a bounded fuzz run, all
# with sanitizer reports fatal.
#   scripts/sanitize.sh [ctest arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 with line tables: stack traces name file and line, and the build stays short on CI's 2 cores. The
# Python module is left out: an extension built with AddressSanitizer does not load into a Python without it.
CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=None \
    "-DCMAKE_CXX_FLAGS=-O1 -gline-tables-only" -DCHARCOAL_SANITIZE=ON -DCHARCOAL_FUZZ=ON \
    -DCHARCOAL_BUILD_BENCHMARKS=OFF -DCHARCOAL_BUILD_VIEWER=OFF -DCHARCOAL_BUILD_PYTHON=OFF >/dev/null
cmake --build build-asan --parallel "$(nproc)"

# Leaks are errors, except in the modules tests/lsan.supp names (the Vulkan driver's, with the reason).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
# Keeps the Vulkan driver and layers mapped until exit, so leak reports name their module (no_dlclose.cpp).
export LD_PRELOAD="$PWD/build-asan/tests/libcharcoal_no_dlclose.so"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
cpu='AtomicFileTest|MeshTest|IsolatedImport|MeshStream|SmoothNormals|BoundingSphere|Camera|PngTest|ExrInputs'
cpu+='|ExrProfiles|CameraTrack|FrameSequence|Flip|ImageDiff|ImageFiles|HeatMap|PassMath|Textures|DiffCli|HostileHeaders'
gpu='NoDataLoss|CompositeGpu|CliRender'
cd build-asan
ctest --output-on-failure --parallel "$(nproc)" --timeout 900 \
    -R "^(($cpu|$gpu)\.|golden_bunny_256$|mesh_reproducers$|fuzz_)" "$@"
