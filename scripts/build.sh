#!/usr/bin/env bash
# Configures and builds charcoal in ./build (Release, Ninja).
#   scripts/build.sh [--target NAME]... [CMake configure arguments...]
# With --target, only those targets and what they need are built (scripts/demo.sh builds the command line
# alone); without, every target, the tests' too.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=()
while [[ $# -ge 2 && "$1" == "--target" ]]; do
    targets+=(--target "$2")
    shift 2
done
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build --parallel "$(nproc)" "${targets[@]}"
