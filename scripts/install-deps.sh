#!/usr/bin/env bash
# Installs everything charcoal needs to build, test and run on Debian 12, from Debian's archive only.
# Idempotent and quick when everything is already there: apt is only called for what is missing.
set -euo pipefail

packages=(
    # toolchain
    build-essential cmake ninja-build pkg-config
    # Vulkan: headers and loader, Mesa's lavapipe software driver, validation layers, glslang, tools
    libvulkan-dev libvulkan1 mesa-vulkan-drivers vulkan-validationlayers glslang-tools spirv-tools vulkan-tools
    # libraries
    libglm-dev libglfw3-dev libopenexr-dev libimath-dev libassimp-dev libcli11-dev libpng-dev zlib1g-dev libgtest-dev
    # OpenColorIO: the beauty's colour space for its luminance (docs/composite.md, "Colour")
    libopencolorio-dev
    # the viewer's panel (Dear ImGui 1.86 with its GLFW and Vulkan backends) and the preset files
    libimgui-dev nlohmann-json3-dev
    # test and demo assets and helpers: the Stanford bunny and friends, a display server, idiff
    glmark2-data xvfb xauth openimageio-tools
    # what a user would pick instead, beside the drawing in its benchmark (bench/drawing.sh, docs/drawing.md):
    # ImageMagick's convert -charcoal and G'MIC's pencilbw
    imagemagick gmic
    # GNU parallel: docs/composite.md's farm recipe, run by the documentation's test like every other command
    parallel
    # the Dask farm driver (docs/farm.md) and its test: dask-scheduler, dask-worker, for /usr/bin/python3
    python3-distributed
    # the Python module (docs/python.md) for /usr/bin/python3: pybind11, the headers, numpy, pytest, and
    # venv + pip + setuptools for `pip install .` into a virtual environment, offline
    pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-venv python3-pip python3-setuptools
    # the Blender add-on's test (docs/blender.md): Blender 3.4, headless (about 40 s to install, 300 MB)
    blender
    # robustness (docs/robustness.md): clang and its libFuzzer/sanitizer runtimes for fuzz/ and the sanitizer
    # build of .ci/run, clang-format for the format check, zzuf for scripts/zzuf-meshes.sh
    clang libclang-rt-14-dev clang-format zzuf
)

missing=()
for package in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#packages[@]} packages present"
    exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: run as root (missing: ${missing[*]})" >&2; exit 1; }
    sudo="sudo"
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
