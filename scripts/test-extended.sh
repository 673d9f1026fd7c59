#!/usr/bin/env bash
# The extended suite, after scripts/test.sh (CI runs both, .ci/run): every command of README.md and
# docs/*.md run as written and their code compiled, the library built from outside (the default generator,
# add_subdirectory, find_package from an installed package, pkg-config), the goldens' sensitivity to every
# parameter, the mesh reproducers, the Dask farm, and the leak soak of 300 Context lifetimes. The ctest
# label `extended` (tests/CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
# The documentation's tests and the drawing benchmark (marks_curve_holds) are the extended suite's alone,
# so the default build leaves them out.
./scripts/build.sh --target charcoal_docs_tests --target charcoal_bench_drawing
cd build
ctest --output-on-failure --parallel "$(nproc)" --timeout 900 --label-regex extended "$@"
