# bench/scenes/figure.py — the drawing benchmark's isolated figure (bench/scenes/README.md): the Stanford
# bunny of glmark2-data alone on a transparent film, a sun and a dim sky. Cycles; passes Combined, Depth,
# Normal, UV, Position, IndexOB, IndexMA, Cryptomatte; the bunny is object index 1, the subject.
#
#   blender -b --factory-startup --python bench/scenes/figure.py -- OUT.exr [960x540]
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene_kit as kit  # noqa: E402

BUNNY = "/usr/share/glmark2/models/bunny.obj"


def build():
    kit.empty_scene()
    bpy.ops.wm.obj_import(filepath=BUNNY, forward_axis="NEGATIVE_Z", up_axis="Y")
    bunny = bpy.context.selected_objects[0]
    # Centred on the origin and about 2 units tall, whatever the file's units.
    bpy.ops.object.origin_set(type="ORIGIN_GEOMETRY", center="BOUNDS")
    bunny.location = (0.0, 0.0, 0.0)
    scale = 2.0 / max(bunny.dimensions)
    bunny.scale = (scale, scale, scale)
    bunny.rotation_euler[2] = 0.5
    kit.finish(bunny, "Bunny", kit.material("Plaster", (0.8, 0.78, 0.75)), 1, smooth=True)
    kit.sun((-4.0, -3.0, 4.0), energy=3.0, angle_degrees=2.0)
    kit.world(0.08, 1.0)
    kit.camera((0.0, -6.8, 1.0), (0.0, 0.0, 0.05), lens=50.0)


def main():
    path, size = kit.arguments()
    build()
    kit.configure(path, size, engine="CYCLES", samples=32, transparent=True)
    kit.render(path)


main()
