#!/usr/bin/env bash
# docs/python.md's pip install, as written: a virtual environment borrowing Debian's numpy and pybind11,
# `pip install --no-build-isolation .` of a copy of the source tree (pip builds the module from scratch
# through setup.py and CMake, offline), then the installed module's picture against the command line's.
#   pip_install.sh PYTHON SOURCE_DIR CHARCOAL WORK_DIR
set -euo pipefail
python=$1 source=$2 charcoal=$3 work=$4
rm -rf "$work"
mkdir -p "$work/src"
# The tracked files, as a clone has them (not the developer's build trees).
git -C "$source" ls-files -z --cached --others --exclude-standard | (cd "$source" && xargs -0 cp --parents -t "$work/src")
"$python" -m venv --system-site-packages "$work/venv"
(cd "$work/src" && "$work/venv/bin/pip" install --no-build-isolation --no-index --quiet .)
fixture="$source/tests/data/blender/cycles_multilayer.exr"
"$charcoal" composite "$fixture" -o "$work/cli.png" --quiet
mkdir "$work/run" && cd "$work/run"  # not the source tree: the installed package is what is imported
../venv/bin/python - "$fixture" <<'PY'
import sys
import charcoal
assert "/venv/" in charcoal.__file__, charcoal.__file__
print("installed", charcoal.__version__, "at", charcoal.__file__)
charcoal.write_png("pip.png", charcoal.Renderer(validation=True).composite(sys.argv[1]))
PY
cmp pip.png ../cli.png
# The pytest plugin is registered by the install (its pytest11 entry point): its fixture is there.
# (Read whole first: grep -q ending the pipe early would fail pytest's write, and the pipe with it.)
fixtures=$(../venv/bin/python -m pytest --fixtures -q -p no:cacheprovider)
grep -q charcoal_renderer <<<"$fixtures"
echo "pip_install: the installed module draws the command line's bytes"
