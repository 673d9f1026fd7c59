#!/usr/bin/env bash
# Cold start of the command line, for CI image tests that run many tiny renders: the wall time of
# `charcoal devices` (the Vulkan loader, its drivers and the instance: the floor), of
# charcoal_bench_draw_floor (the least a program that draws does: a device, one trivial pipeline, one 64x48
# draw, a readback and a PNG; bench/draw_floor.cpp), of `charcoal render` of glmark2's cube at 64x48 and of
# `charcoal composite` of a 64x48 EXR G-buffer, each the median of N runs, interleaved so machine load
# affects all alike, from the second run on (the pipeline cache warm). Prints each median and its ratio to
# the floor. Usage: bench/cold_start.sh [RUNS] (default 5), after scripts/build.sh; CHARCOAL=path times
# another build of the command (say, main's, to compare).
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
charcoal=${CHARCOAL:-./build/bin/charcoal}
draw_floor=./build/bin/charcoal_bench_draw_floor
cmake --build build --target charcoal_bench_draw_floor > /dev/null # not in the default build
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cube=/usr/share/glmark2/models/cube.3ds
$charcoal gbuffer $cube -o "$work/cube.exr" --size 64x48 -q
# Warm the pipeline cache (and the page cache) once for each command.
$charcoal render $cube -o "$work/warm.png" --size 64x48 -q
$charcoal composite "$work/cube.exr" -o "$work/warm.png" -q
$draw_floor "$work/warm.png"
now_ms() { date +%s%N | awk '{ printf "%.1f", $1 / 1e6 }'; }
time_ms() { # command...: its wall time in ms
    local start end
    start=$(now_ms)
    "$@" > /dev/null
    end=$(now_ms)
    awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f\n", b - a }'
}
: > "$work/devices" && : > "$work/draw" && : > "$work/render" && : > "$work/composite"
for _ in $(seq "$runs"); do
    time_ms $charcoal devices >> "$work/devices"
    time_ms $draw_floor "$work/out.png" >> "$work/draw"
    time_ms $charcoal render $cube -o "$work/out.png" --size 64x48 -q >> "$work/render"
    time_ms $charcoal composite "$work/cube.exr" -o "$work/out.png" -q >> "$work/composite"
done
median() { sort -n "$1" | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
floor=$(median "$work/devices")
printf '%-44s %10s %8s\n' "command (median of $runs, warm pipeline cache)" "ms" "ratio"
printf '%-44s %10.1f %8.2f\n' "charcoal devices (floor)" "$floor" 1
for step in draw render composite; do
    m=$(median "$work/$step")
    label="charcoal $step, 64x48"
    [ $step = draw ] && label="the draw floor (one trivial draw), 64x48"
    [ $step = render ] && label="charcoal render cube.3ds, 64x48"
    [ $step = composite ] && label="charcoal composite of a 64x48 EXR"
    printf '%-44s %10.1f %8.2f\n' "$label" "$m" "$(awk -v a="$m" -v b="$floor" 'BEGIN { print a / b }')"
done
