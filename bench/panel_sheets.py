#!/usr/bin/env python3
"""The blind panel's contact sheets (docs/drawing.md, "The blind panels").

    bench/panel_sheets.py DRAWINGS OUT KEY SEED [METHOD,...] [--scenes SCENE,...] [--crop SCENE=WxH+X+Y,...]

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
    crops = {}
    if "--crop" in argv:
        at = argv.index("--crop")
        if at + 1 >= len(argv):
            sys.exit("panel_sheets.py: --crop needs SCENE=WxH+X+Y[,SCENE=WxH+X+Y...]")
        for item in argv[at + 1].split(","):
            scene, _, geometry = item.partition("=")
            if not re.fullmatch(r"\d+x\d+\+\d+\+\d+", geometry):
                sys.exit(f"panel_sheets.py: --crop {item!r}: expected SCENE=WxH+X+Y, e.g. still_life=480x270+140+120")
            crops[scene] = geometry
        del argv[at : at + 2]
    if len(argv) not in (5, 6):
        sys.exit(__doc__)
    drawings, out, key_file, seed = argv[1:5]
    methods_used = argv[5].split(",") if len(argv) == 6 else METHODS
    if not 2 <= len(methods_used) <= 6:
        sys.exit(f"panel_sheets.py: {len(methods_used)} methods given, expected 2 to 6 (a sheet is 3x2)")
    rng = random.Random(int(seed))
    os.makedirs(out, exist_ok=True)
    key = {}
    for n, scene in enumerate(scenes, start=1):
        methods = list(methods_used)
        rng.shuffle(methods)
        letters = "ABCDEF"[: len(methods)]
        args = ["montage"]
        for letter, method in zip(letters, methods):
            picture = os.path.join(drawings, f"{scene}_{method}.png")
            if not os.path.exists(picture):
                sys.exit(f"panel_sheets.py: {picture} is missing: run bench/drawing.sh --out {drawings} first")
            args += ["-label", letter, picture + (f"[{crops[scene]}]" if scene in crops else "")]
        sheet = os.path.join(out, f"sheet_{n}.png")
        size = crops[scene].split("+")[0] if scene in crops else "640x360"
        args += ["-font", FONT, "-tile", "3x2", "-geometry", f"{size}+10+10", "-pointsize", "30",
                 "-background", "#e8e8e8", sheet]
        subprocess.run(args, check=True)
        key[f"sheet_{n}"] = {"scene": scene, "labels": dict(zip(letters, methods))}
    with open(key_file, "w") as f:
        json.dump(key, f, indent=1)
    print(f"panel_sheets.py: wrote {len(scenes)} sheets to {out}, the key to {key_file}")


if __name__ == "__main__":
    main()
