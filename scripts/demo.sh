#!/usr/bin/env bash
# Quick start, first command: installs the packages, builds the command line (only what it needs: the tests
# are scripts/test.sh's), and renders the Stanford bunny as a charcoal drawing on paper into out/bunny.png.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh --target charcoal_cli
mkdir -p out
./build/bin/charcoal render /usr/share/glmark2/models/bunny.obj -o out/bunny.png --size 1024x768 --timings
echo "demo: wrote $PWD/out/bunny.png"
echo "demo: the command line is build/bin/charcoal (export PATH=\"$PWD/build/bin:\$PATH\" to type charcoal)"
