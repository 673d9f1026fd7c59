#!/usr/bin/env bash
# The drawing benchmark (docs/drawing.md, "Measured"): renders the Blender scenes of bench/scenes/ with
# Blender 3.4 (headless; cached in build/bench-scenes/ until a scene's script changes), then runs
# charcoal_bench_drawing over them: charcoal's default and --grain classic beside ImageMagick's
# convert -charcoal 2 and G'MIC's pencilbw, measured against each scene's G-buffer.
#
#   bench/drawing.sh [--size WIDTHxHEIGHT] [charcoal_bench_drawing flags...]
#
# --size: the scenes' resolution (default 960x540). Needs blender, imagemagick and gmic
# (scripts/install-deps.sh installs them) and a build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
size=960x540
if [ "${1:-}" = "--size" ]; then
    size=$2
    shift 2
fi
scenes="build/bench-scenes/$size"
mkdir -p "$scenes"
for scene in still_life interior figure; do
    script="bench/scenes/$scene.py"
    # The scene is rendered again when its script or the kit it shares changes.
    stamp="$scenes/$scene.stamp"
    digest=$(cat "$script" bench/scenes/scene_kit.py | sha256sum | cut -c1-16)
    if [ -f "$scenes/$scene.exr" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$digest" ]; then continue; fi
    echo "drawing.sh: rendering $scene at $size with Blender"
    blender -b --factory-startup --python "$script" -- "$scenes/$scene.exr" "$size" > "$scenes/$scene.log" 2>&1 ||
        { echo "drawing.sh: Blender failed on $script (log: $scenes/$scene.log)" >&2; exit 1; }
    echo "$digest" > "$stamp"
done
cmake --build build --target charcoal_bench_drawing > /dev/null # not in the default build
exec build/bin/charcoal_bench_drawing --scenes "$scenes" "$@"
