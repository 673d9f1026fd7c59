#!/usr/bin/env python3
"""The blind panel's contact sheets (docs/drawing.md, "The blind panels").

    bench/panel_sheets.py DRAWINGS OUT KEY SEED [METHOD,...] [--scenes SCENE,...] [--crop SCENE=WxH+X+Y,...]
                          [--details SCENE=WxH+X+Y,...] [--judges N]

DRAWINGS is the folder charcoal_bench_drawing --out wrote (<scene>_default.png, _classic.png,
_imagemagick.png, _gmic.png, _beauty.png for still_life, interior and figure). For each scene it shuffles
the methods (those five, or up to six named, each a <scene>_<method>.png in DRAWINGS: a variant drawn by
hand beside them) with SEED, labels them A, B, ... and tiles them on one sheet, OUT/sheet_<n>.png, with
ImageMagick's montage; KEY gets which letter is which, for after the verdicts. The judges see the sheets
only: no file names, no method names, no project. --scenes names other scenes than those three (the
pictures <scene>_<method>.png in DRAWINGS, made by hand: raster renders, say). --crop shows each named
scene's pictures cut to one rectangle at full size instead of whole and scaled to 640x360: a sheet of six
960x540 pictures reaches the judges at about 500 pixels a picture, too small for the strokes' own texture
(docs/drawing.md, panels 36 and 37); a sheet of six 480x270 crops is 1480 pixels across, shown whole.
--details SCENE=WxH+X+Y,... writes, beside each whole sheet, OUT/detail_<n>.png: the same pictures under
the same letters cut to that rectangle at full size, so a judge sees the whole and the detail of one
picture by one letter.

--judges N gives each of N judges a shuffle of their own (SEED's N streams), in OUT/judge_<k>/, the key
then one entry per judge. With one shuffle for every judge, a near-identical candidate that falls on the
sheet's first row is picked first by most of them: in panels 46, 48 and 49 the picture labelled B was
ranked first in 10, 10 and 7 of 18 rankings whatever it was (docs/drawing.md, "The blind panels"), so the
judges of one shuffle are one sample of where the candidates sit, not six.
"""
import json
import os
import random
import re
import subprocess
import sys

SCENES = ["still_life", "interior", "figure"]
METHODS = ["default", "classic", "imagemagick", "gmic", "beauty"]
FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf"


def main():
    argv = list(sys.argv)
    scenes = SCENES
    if "--scenes" in argv:
        at = argv.index("--scenes")
        if at + 1 >= len(argv):
            sys.exit("panel_sheets.py: --scenes needs a comma-separated list of scenes")
        scenes = argv[at + 1].split(",")
        del argv[at : at + 2]
    crops = rectangles(argv, "--crop")
    details = rectangles(argv, "--details")
    judges = 0
    if "--judges" in argv:
        at = argv.index("--judges")
        if at + 1 >= len(argv) or not argv[at + 1].isdigit() or not 1 <= int(argv[at + 1]) <= 12:
            sys.exit("panel_sheets.py: --judges needs a number of judges, 1 to 12")
        judges = int(argv[at + 1])
        del argv[at : at + 2]
    if len(argv) not in (5, 6):
        sys.exit(__doc__)
    drawings, out, key_file, seed = argv[1:5]
    methods_used = argv[5].split(",") if len(argv) == 6 else METHODS
    if not 2 <= len(methods_used) <= 6:
        sys.exit(f"panel_sheets.py: {len(methods_used)} methods given, expected 2 to 6 (a sheet is 3x2)")
    if judges == 0:
        key = write_sheets(drawings, out, random.Random(int(seed)), scenes, methods_used, crops, details)
        where = out
    else:
        # Judge k's stream: the seed's, k-th. Each judge's sheets are shuffled apart from the others'.
        key = {f"judge_{k}": write_sheets(drawings, os.path.join(out, f"judge_{k}"),
                                          random.Random(int(seed) * 1000 + k), scenes, methods_used, crops, details)
               for k in range(1, judges + 1)}
        where = f"{out}/judge_{{1..{judges}}}"
    with open(key_file, "w") as f:
        json.dump(key, f, indent=1)
    print(f"panel_sheets.py: wrote {len(scenes)} sheets to {where}, the key to {key_file}")


def rectangles(argv, option):
    """SCENE=WxH+X+Y,... after `option` in argv (removed from it), as {scene: geometry}."""
    found = {}
    if option in argv:
        at = argv.index(option)
        if at + 1 >= len(argv):
            sys.exit(f"panel_sheets.py: {option} needs SCENE=WxH+X+Y[,SCENE=WxH+X+Y...]")
        for item in argv[at + 1].split(","):
            scene, _, geometry = item.partition("=")
            if not re.fullmatch(r"\d+x\d+\+\d+\+\d+", geometry):
                sys.exit(f"panel_sheets.py: {option} {item!r}: expected SCENE=WxH+X+Y, e.g. still_life=480x270+140+120")
            found[scene] = geometry
        del argv[at : at + 2]
    return found


def montage(pictures, letters, size, sheet):
    args = ["montage"]
    for letter, picture in zip(letters, pictures):
        args += ["-label", letter, picture]
    args += ["-font", FONT, "-tile", "3x2", "-geometry", f"{size}+10+10", "-pointsize", "30",
             "-background", "#e8e8e8", sheet]
    subprocess.run(args, check=True)


def write_sheets(drawings, out, rng, scenes, methods_used, crops, details):
    """One sheet per scene in `out` (and its detail sheet), the methods shuffled by `rng`; returns the key."""
    os.makedirs(out, exist_ok=True)
    key = {}
    for n, scene in enumerate(scenes, start=1):
        methods = list(methods_used)
        rng.shuffle(methods)
        letters = "ABCDEF"[: len(methods)]
        pictures = []
        for method in methods:
            picture = os.path.join(drawings, f"{scene}_{method}.png")
            if not os.path.exists(picture):
                sys.exit(f"panel_sheets.py: {picture} is missing: run bench/drawing.sh --out {drawings} first")
            pictures.append(picture)
        whole = [p + (f"[{crops[scene]}]" if scene in crops else "") for p in pictures]
        montage(whole, letters, crops[scene].split("+")[0] if scene in crops else "640x360",
                os.path.join(out, f"sheet_{n}.png"))
        if scene in details:
            montage([f"{p}[{details[scene]}]" for p in pictures], letters, details[scene].split("+")[0],
                    os.path.join(out, f"detail_{n}.png"))
        key[f"sheet_{n}"] = {"scene": scene, "labels": dict(zip(letters, methods))}
    return key


if __name__ == "__main__":
    main()
