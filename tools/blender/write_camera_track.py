# tools/blender/write_camera_track.py — the camera track of frames rendered without the add-on (docs/blender.md),
# for `charcoal composite --camera-track`, in one command from the .blend they were rendered from:
#
#   blender -b scene.blend --python-exit-code 1 --python tools/blender/write_camera_track.py -- \
#       out/camera_track.json [--frames FIRST-LAST[:STEP]] [--scene NAME]
#
# The scene camera at every frame of the scene's range and step (or --frames), with the projection of its
# render settings (resolution, percentage, pixel aspect, sensor fit, shift): the track the add-on writes
# beside the frames it renders, made by the same function (charcoal_blender.py's camera_track). Blender 3.4
# writes no camera matrix into its EXRs, so without a track `composite` assumes a 50 mm lens for positions
# from depth (dynamic paper, grain on positions) and says so. The track is written whole and then renamed:
# a failed run leaves no file and an existing track untouched. With --python-exit-code 1, Blender exits 1
# when it fails (without it, Blender exits 0 whatever a script does).
import argparse
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import charcoal_blender  # noqa: E402 (found beside this script, wherever it is run from)


def fail(message):
    print("write_camera_track: " + message, file=sys.stderr, flush=True)
    sys.exit(1)


def frame_range(spec, scene):
    """--frames FIRST-LAST[:STEP] or FRAME; the scene's own range and step when not given."""
    if spec is None:
        return range(scene.frame_start, scene.frame_end + 1, scene.frame_step)
    try:
        span, _, step = spec.partition(":")
        first, dash, last = span.partition("-")
        first = int(first)
        last = int(last) if dash else first
        step = int(step) if step else 1
    except ValueError:
        fail("--frames %r is not FIRST-LAST[:STEP] or FRAME (whole numbers, e.g. 1-250 or 1-250:2)" % spec)
    if last < first or step < 1:
        fail("--frames %r: expected FIRST <= LAST and STEP >= 1" % spec)
    return range(first, last + 1, step)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="write_camera_track.py", description="the scene camera of every "
                                     "frame, as `charcoal composite --camera-track` reads it")
    parser.add_argument("output", help="the track to write, e.g. out/camera_track.json")
    parser.add_argument("--frames", help="FIRST-LAST[:STEP] or FRAME (default: the scene's range and step)")
    parser.add_argument("--scene", help="the scene to read (default: the file's active scene)")
    args = parser.parse_args(argv)
    if args.scene is not None and args.scene not in bpy.data.scenes:
        fail("no scene %r in %s (it has: %s)" % (args.scene, bpy.data.filepath or "the file",
                                                 ", ".join(s.name for s in bpy.data.scenes)))
    scene = bpy.data.scenes[args.scene] if args.scene is not None else bpy.context.scene
    frames = frame_range(args.frames, scene)
    output = os.path.abspath(args.output)
    try:
        charcoal_blender.write_camera_track(scene, frames, output)
    except (RuntimeError, OSError) as error:
        fail("cannot write %s from scene '%s': %s" % (output, scene.name, error))
    print("write_camera_track: wrote %d frame(s) of scene '%s' (%dx%d) to %s" %
          (len(frames), scene.name, round(scene.render.resolution_x * scene.render.resolution_percentage / 100),
           round(scene.render.resolution_y * scene.render.resolution_percentage / 100), output), flush=True)


main()
