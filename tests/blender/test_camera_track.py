# tests/blender/test_camera_track.py — tools/blender/write_camera_track.py, the camera track of frames rendered
# without the add-on, in a real headless Blender 3.4:
#
#   blender -b --factory-startup --python-exit-code 1 --python test_camera_track.py -- SCRIPT_DIR WORK
#
# A scene whose camera dollies and rolls over 3 frames is saved as a .blend; the script run on it (a second
# Blender, as a user runs it, from a folder that is not the repository's) must write the track the add-on's
# own camera_track gives for those frames, number for number; --frames and --scene choose what it reads; and
# a bad --frames, an unknown scene and a scene without a camera must each exit 1 naming what was wrong,
# leaving no file and an existing track as it was.
import json
import math
import os
import shutil
import subprocess
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_test_kit import check, fail, look_at  # noqa: E402 (beside this script)


def build_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = 160, 90
    scene.frame_start, scene.frame_end = 1, 3
    bpy.ops.mesh.primitive_cube_add(size=1.0)
    bpy.ops.object.camera_add(location=(0.0, -4.5, 2.0))
    camera = bpy.context.active_object
    camera.data.lens = 35.0
    scene.camera = camera
    look_at(camera, (0, 0, 0.5))
    camera.keyframe_insert("location", frame=1)
    camera.keyframe_insert("rotation_euler", frame=1)
    camera.location = (0.5, -3.5, 1.6)
    look_at(camera, (0, 0, 0.5))
    camera.rotation_euler.y += math.radians(12)
    camera.keyframe_insert("location", frame=3)
    camera.keyframe_insert("rotation_euler", frame=3)
    return scene


def run(blend, work, *args):
    command = [bpy.app.binary_path, "-b", "--factory-startup", blend, "--python-exit-code", "1", "--python",
               SCRIPT, "--"] + list(args)
    done = subprocess.run(command, cwd=work, capture_output=True, text=True, timeout=120)
    return done.returncode, done.stdout + done.stderr


def same_track(written, expected, what):
    check([e["frame"] for e in written["frames"]] == [e["frame"] for e in expected["frames"]],
          "%s: frames %s, expected %s" % (what, [e["frame"] for e in written["frames"]],
                                          [e["frame"] for e in expected["frames"]]))
    for w, e in zip(written["frames"], expected["frames"]):
        for key in ("worldToCamera", "worldToNDC"):
            error = max(abs(a - b) for a, b in zip(w[key], e[key]))
            check(error < 1e-6, "%s: frame %d's %s differs from the add-on's by %g" % (what, w["frame"], key, error))


args = sys.argv[sys.argv.index("--") + 1:]
SCRIPT = os.path.join(os.path.abspath(args[0]), "write_camera_track.py")
work = os.path.abspath(args[1])
shutil.rmtree(work, ignore_errors=True)
os.makedirs(os.path.join(work, "elsewhere"))
sys.path.insert(0, os.path.abspath(args[0]))
import charcoal_blender  # noqa: E402

scene = build_scene()
blend = os.path.join(work, "scene.blend")
bpy.ops.wm.save_as_mainfile(filepath=blend)
expected = charcoal_blender.camera_track(scene, range(1, 4))
check(expected["frames"][0]["worldToNDC"] != expected["frames"][2]["worldToNDC"], "the camera does not move")

# The whole range, from another folder, to a path relative to it.
elsewhere = os.path.join(work, "elsewhere")
code, out = run(blend, elsewhere, "tracks/camera_track.json")
track_path = os.path.join(elsewhere, "tracks", "camera_track.json")
check(code == 0 and os.path.isfile(track_path), "the script failed (exit %d):\n%s" % (code, out))
check("wrote 3 frame(s) of scene 'Scene' (160x90)" in out, "it did not say what it wrote:\n" + out)
with open(track_path) as f:
    written = json.load(f)
check(written.get("charcoal_camera_track") == 1, "not a camera track: %s" % list(written))
same_track(written, expected, "the scene's range")

# A part of the range, by --frames, and a scene by name.
code, out = run(blend, elsewhere, "part.json", "--frames", "2-3", "--scene", "Scene")
check(code == 0, "--frames 2-3 failed (exit %d):\n%s" % (code, out))
with open(os.path.join(elsewhere, "part.json")) as f:
    same_track(json.load(f), {"frames": expected["frames"][1:]}, "--frames 2-3")

# Bad input: exit 1, the value named, no file, the existing track untouched.
before = open(track_path).read()
for bad, says in ((["--frames", "3-1"], "--frames '3-1'"), (["--frames", "two"], "--frames 'two'"),
                  (["--scene", "Nope"], "no scene 'Nope'")):
    code, out = run(blend, elsewhere, "tracks/camera_track.json", *bad)
    check(code == 1, "%s exited %d, expected 1:\n%s" % (bad, code, out))
    check(says in out, "%s: the message does not name it (%r):\n%s" % (bad, says, out))
    check(open(track_path).read() == before, "%s changed the existing track" % bad)
bpy.data.objects.remove(scene.camera)
no_camera = os.path.join(work, "no_camera.blend")
bpy.ops.wm.save_as_mainfile(filepath=no_camera)
code, out = run(no_camera, elsewhere, "none.json")
check(code == 1 and "has no scene camera" in out, "a scene without a camera: exit %d:\n%s" % (code, out))
leftovers = [name for name in os.listdir(elsewhere) if name.startswith("none.json")]
check(not leftovers, "a failed run left %s" % leftovers)
print("test_camera_track: the track is the add-on's; --frames and --scene choose; bad input leaves no file")
