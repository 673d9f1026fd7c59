#!/usr/bin/env bash
# Renders the pictures of README.md with the charcoal command line itself (after scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
charcoal=./build/bin/charcoal
models=/usr/share/glmark2/models
out=docs/images
mkdir -p "$out"
$charcoal render $models/bunny.obj -o $out/bunny.png --size 800x600 -q
$charcoal render $models/bunny.obj -o $out/bunny_sharp.png --size 400x300 --ratio 0.2 -q
$charcoal render $models/bunny.obj -o $out/bunny_smudged.png --size 400x300 --ratio 0.9 -q
$charcoal render $models/bunny.obj -o $out/bunny_sepia.png --size 400x300 --alpha 3 \
    --ink-color 0.17,0.1,0.06 --paper-color 0.97,0.93,0.84 -q
$charcoal render $models/bunny.obj -o $out/bunny_laid.png --size 400x300 --paper-pattern laid -q
$charcoal textures --alpha 4.5 -o $out/textures -q
$charcoal render $models/horse.3ds -o $out/horse.png --size 400x300 --yaw 60 -q
$charcoal render $models/bunny.obj -o $out/bunny_classic.png --size 400x300 --grain classic -q
# The grain (docs/grain.md): the bunny turning in front of the camera and the light (the camera and the light
# orbit together), with the article's grain and the coherent one; then a quad close up and five times as far.
turn=$(mktemp -d)
for i in $(seq 0 23); do
    yaw=$((i * 15))
    light=$(awk -v t="$yaw" 'BEGIN { a = t * 3.14159265 / 180; printf "%.5f,0.6,%.5f", -cos(a) + 0.6 * sin(a), sin(a) + 0.6 * cos(a) }')
    for grain in classic coherent; do
        $charcoal render $models/bunny.obj -o "$turn/$grain.$(printf %04d "$i").png" --size 256x192 --yaw "$yaw" \
            --light "$light" --grain $grain -q
    done
done
for grain in classic coherent; do
    $charcoal animate "$turn/$grain.####.png" --frames 0-23 --fps 12 -o $out/turntable_$grain.png -q
done
rm -rf "$turn"
# Dynamic paper (docs/composite.md): 24 G-buffers of the bunny, frame i made with the camera flags `$1 i`
# prints, drawn on a page fixed to the screen and on one that moves with the camera (--dynamic-paper),
# embossed (the default page is flat) and in higher relief so the page shows at this size:
# $out/$2_paper_fixed.png and $out/$2_paper_dynamic.png.
paper_motion() {
    local camera_flags=$1 name=$2 frames i page
    frames=$(mktemp -d)
    for i in $(seq 0 23); do
        # shellcheck disable=SC2046 # the flags are words
        $charcoal gbuffer $models/bunny.obj -o "$frames/gb.$(printf %04d "$i").exr" --size 256x192 \
            $($camera_flags "$i") -q
    done
    for page in fixed dynamic; do
        flag=()
        [ $page = dynamic ] && flag=(--dynamic-paper)
        $charcoal composite "$frames/gb.####.exr" -o "$frames/$page.####.png" --paper-emboss 1 --paper-relief 1.5 \
            "${flag[@]}" -q
        $charcoal animate "$frames/$page.####.png" --frames 0-23 --fps 12 -o "$out/${name}_paper_$page.png" -q
    done
    rm -rf "$frames"
}
# A dolly towards the bunny from 3.6 to 2.4 radii, and a camera roll from 0 to 30 degrees.
dolly_flags() { awk -v i="$1" 'BEGIN { printf "--distance %.4f", 3.6 * (2 / 3) ^ (i / 23) }'; }
roll_flags() { awk -v i="$1" 'BEGIN { printf "--roll %.4f", 30 * i / 23 }'; }
paper_motion dolly_flags dolly
paper_motion roll_flags roll
# The quad fills a 1024x1024 frame at 1.6 radii and a fifth of it at 8: the middle 256x256 of each, 1:1,
# keyed as lit (as charcoal_bench_coherence measures it: the default key would lift the grazing light's
# even tone to bare paper).
quad=$(mktemp -d)
for grain in classic coherent; do
    for distance in 1.6 8; do
        $charcoal render tests/data/meshes/quad.obj -o "$quad/frame.png" --size 1024x1024 --yaw 0 --pitch 0 \
            --distance $distance --light 0.956,0,0.294 --paper-relief 0 --grain $grain \
            --key manual --white-point 1 --black-point 0 --key-gamma 1 -q
        oiiotool "$quad/frame.png" --cut 256x256+384+384 -o $out/quad_${grain}_$distance.png
    done
done
rm -rf "$quad"
# The heat-map legend: the golden bunny against a render whose light moved a little.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
$charcoal render $models/bunny.obj -o "$tmp/moved_light.png" --size 256x256 --light -1,0.62,0.6 -q
$charcoal diff "$tmp/moved_light.png" tests/goldens/bunny_256_coherent.png --warn 0.004 --fail 0.02 --fail-percent 1 \
    --diff $out/diff_heatmap.png > /dev/null || true
cp tests/goldens/bunny_256_coherent.png $out/golden_bunny_256.png
cp "$tmp/moved_light.png" $out/moved_light_256.png
# A real Blender Cycles multilayer EXR (tests/data/blender), its beauty and its drawing with no flags.
blender_exr=tests/data/blender/cycles_multilayer.exr
$charcoal composite $blender_exr -o $out/blender_composite.png -q
oiiotool $blender_exr --ch ViewLayer.Combined.R,ViewLayer.Combined.G,ViewLayer.Combined.B,ViewLayer.Combined.A \
    --chnames R,G,B,A --tocolorspace sRGB -d uint8 -o $out/blender_beauty.png
# charcoal sweep: ratio across, alpha down, on the bunny.
$charcoal sweep $models/bunny.obj -o $out/sweep_ratio_alpha.png --vary ratio=0.2,0.5,0.8 --vary alpha=1..4:4 \
    --size 200x150 -q
# The viewer's panel over the Blender fixture, three parameters set through it by scripted input.
cat > "$tmp/panel.script" <<'SCRIPT'
set ratio 0.35
set alpha 3.5
choose grain classic
wait 40
quit
SCRIPT
xvfb-run -a -s "-screen 0 1280x1024x24" ./build/bin/charcoal_viewer $blender_exr --size 900x620 \
    --script "$tmp/panel.script" --window-screenshot $out/viewer_panel.png > /dev/null
# The drawing (docs/drawing.md, README): the drawing benchmark's Blender scenes (bench/scenes/, rendered
# by bench/drawing.sh and cached), each drawn with no flags, and the still life beside its beauty, the
# article's grain and ImageMagick's filter; the benchmark writes all of them. (still_life_before.png is
# not made here: it is the default of the tree before the drawing model, commit bae17fc, kept as it was.)
bench/drawing.sh --out "$tmp/drawings" > /dev/null
mkdir -p $out/drawing
for scene in still_life interior figure; do
    cp "$tmp/drawings/${scene}_default.png" $out/drawing/$scene.png
done
for method in beauty classic imagemagick; do
    convert "$tmp/drawings/still_life_$method.png" -resize 640x360 $out/drawing/still_life_$method.png
done
# The gallery: three models, the article's grain and the coherent default, and three media.
sepia=(--ink-color 0.24,0.13,0.07 --paper-color 0.96,0.92,0.83)
chalk=(--medium light --ink-color 0.98,0.97,0.94 --paper-color 0.38,0.40,0.44 --oversaturation 1 --ambient 0)
gallery() { # name, then the command up to its output flag
    local name=$1
    shift
    "$@" -o $out/gallery/${name}_classic.png --grain classic -q
    "$@" -o $out/gallery/${name}_coherent.png -q
    "$@" -o $out/gallery/${name}_sepia.png "${sepia[@]}" -q
    "$@" -o $out/gallery/${name}_chalk.png "${chalk[@]}" -q
}
mkdir -p $out/gallery
gallery bunny $charcoal render $models/bunny.obj --size 300x225
gallery horse $charcoal render $models/horse.3ds --size 300x225 --yaw 60
gallery blender $charcoal composite $blender_exr
$charcoal render $models/bunny.obj -o $out/abstraction_off.png --size 400x300 --abstraction 0 -q
$charcoal render $models/bunny.obj -o $out/abstraction_on.png --size 400x300 -q
# docs/figures.md: its own command blocks, run as written in a scratch folder, their pictures kept.
figures=$(mktemp -d)
awk '/^```sh$/ { inside = 1; next } /^```$/ { inside = 0 } inside' docs/figures.md > "$figures/figures.sh"
(cd "$figures" && PATH="$OLDPWD/build/bin:$PATH" bash -euo pipefail figures.sh)
mkdir -p $out/figures
mv "$figures"/out/figures/figure-*.png "$figures"/out/figures/debug-*.png $out/figures/
rm -rf "$figures"
# The Blender add-on's panel (docs/blender.md), drawn by Blender 3.4 itself under Xvfb.
empty=$(mktemp -d)
blender -b --factory-startup --python-expr "import bpy; bpy.ops.wm.save_as_mainfile(filepath='$empty/empty.blend')" >/dev/null
xvfb-run -a -s "-screen 0 1000x1100x24" blender "$empty/empty.blend" --python scripts/blender-panel-screenshot.py \
    -- "$PWD/$out/blender_panel.png" >/dev/null
rm -rf "$empty"
