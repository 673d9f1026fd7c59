# tests/blender/blender_test_kit.py — what the headless Blender tests share (test_blender_addon.py,
# test_camera_track.py): failing with a message Blender's --python-exit-code turns into exit 1, and aiming
# an object (a camera, a sun) at a point.
import sys

from mathutils import Vector


def fail(message):
    print("FAIL: " + message, file=sys.stderr, flush=True)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def look_at(obj, target):
    obj.rotation_euler = (Vector(target) - obj.location).to_track_quat("-Z", "Y").to_euler()
