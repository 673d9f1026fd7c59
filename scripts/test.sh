#!/usr/bin/env bash
# Quick start, second command: installs the packages, builds, and runs the test suite with ctest (under
# 8 minutes on 2 cores from a clean build). Every GPU test runs on the headless Vulkan device under the
# validation layers. The extended suite (scripts/test-extended.sh: the documentation's commands as
# written, builds from outside, the farm, the leak soak) is left to it; CI runs both.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
cd build
ctest --output-on-failure --parallel "$(nproc)" --timeout 600 --label-exclude extended
