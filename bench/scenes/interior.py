# bench/scenes/interior.py — the drawing benchmark's interior, an engine's kind of G-buffer (bench/scenes/
# README.md): a room's corner (floor, two walls, a skirting, a window the sun falls through) with a table, a
# chair, a shelf of books, a lamp and a rug, rendered by EEVEE, Blender's rasterizer: no UV, no object index,
# the objects told apart by Cryptomatte. Passes Combined, Depth, Normal, Cryptomatte; the camera beside it
# as the add-on writes it (OUT.exr's name with .camera.json), so positions can be rebuilt from depth.
#
#   blender -b --factory-startup --python bench/scenes/interior.py -- OUT.exr [960x540]
import math
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene_kit as kit  # noqa: E402


def box(name, mat, index, location, size, rotation_z=0.0):
    bpy.ops.mesh.primitive_cube_add(size=1.0, location=location, rotation=(0, 0, math.radians(rotation_z)))
    obj = kit.active()
    obj.scale = size
    return kit.finish(obj, name, mat, index)


def build():
    kit.empty_scene()
    plaster = kit.material("Plaster", (0.8, 0.78, 0.74))
    boards = kit.material("Boards", (0.45, 0.36, 0.28))
    wood = kit.material("Oak", (0.55, 0.42, 0.3))
    paint = kit.material("Paint", (0.7, 0.72, 0.7))
    cloth = kit.material("Rug", (0.5, 0.3, 0.25))
    paper = kit.material("Books", (0.6, 0.55, 0.5))
    brass = kit.material("Brass", (0.7, 0.6, 0.4), roughness=0.35, specular=0.5)

    box("Floor", boards, 1, (0.0, 0.0, -0.05), (8.0, 8.0, 0.1))
    box("BackWall", plaster, 2, (0.0, 2.55, 1.5), (8.0, 0.1, 3.0))
    # The left wall with a window: four pieces around the opening.
    # The left wall with a window: four pieces around the opening (y -0.5..1.3, z 0.9..2.2), none overlapping
    # another (coplanar overlaps would z-fight into stippled normals and IDs).
    box("LeftWallLow", plaster, 3, (-2.55, 0.0, 0.45), (0.1, 8.0, 0.9))
    box("LeftWallHigh", plaster, 3, (-2.55, 0.0, 2.6), (0.1, 8.0, 0.8))
    box("LeftWallBack", plaster, 3, (-2.55, 2.65, 1.55), (0.1, 2.7, 1.3))
    box("LeftWallFront", plaster, 3, (-2.55, -2.25, 1.55), (0.1, 3.5, 1.3))
    box("Ceiling", plaster, 2, (0.0, 0.0, 3.05), (8.0, 8.0, 0.1))
    box("Skirting", paint, 4, (0.0, 2.48, 0.06), (8.0, 0.04, 0.12))

    # The table: a top and four legs.
    box("TableTop", wood, 5, (0.1, 0.8, 0.75), (1.6, 0.9, 0.05), rotation_z=8)
    for i, (x, y) in enumerate([(-0.62, 0.48), (0.78, 0.68), (-0.58, 1.16), (0.82, 1.36)]):
        box("TableLeg%d" % i, wood, 6 + i, (x, y, 0.37), (0.06, 0.06, 0.74), rotation_z=8)
    # A chair: seat, back and legs.
    box("ChairSeat", paint, 10, (1.35, -0.2, 0.45), (0.45, 0.45, 0.04), rotation_z=-25)
    box("ChairBack", paint, 10, (1.5, 0.0, 0.8), (0.45, 0.04, 0.7), rotation_z=-25)
    for i, (x, y) in enumerate([(1.2, -0.45), (1.6, -0.3), (1.1, -0.05), (1.5, 0.1)]):
        box("ChairLeg%d" % i, paint, 11 + i, (x, y, 0.22), (0.04, 0.04, 0.44), rotation_z=-25)
    # A shelf on the back wall with books.
    box("Shelf", wood, 15, (1.4, 2.35, 1.55), (1.4, 0.3, 0.04))
    for i in range(7):
        height = 0.22 + 0.05 * ((i * 3) % 4)
        box("Book%d" % i, paper, 16 + i, (0.85 + 0.14 * i, 2.35, 1.57 + height / 2), (0.1, 0.24, height),
            rotation_z=0 if i != 5 else 12)
    # Things on the table: a bowl, a bottle, a lamp.
    bpy.ops.mesh.primitive_uv_sphere_add(segments=48, ring_count=24, radius=0.16, location=(-0.2, 0.75, 0.9))
    kit.finish(kit.active(), "Bowl", brass, 23, smooth=True)
    bpy.ops.mesh.primitive_cylinder_add(vertices=48, radius=0.07, depth=0.42, location=(0.35, 0.95, 0.99))
    kit.finish(kit.active(), "Bottle", paint, 24, smooth=True)
    bpy.ops.mesh.primitive_cone_add(vertices=48, radius1=0.22, radius2=0.08, depth=0.25, location=(0.65, 1.05, 1.35))
    kit.finish(kit.active(), "LampShade", paper, 25, smooth=True)
    bpy.ops.mesh.primitive_cylinder_add(vertices=24, radius=0.015, depth=0.5, location=(0.65, 1.05, 1.0))
    kit.finish(kit.active(), "LampStem", brass, 26, smooth=True)
    # A rug on the floor.
    box("Rug", cloth, 27, (0.3, -0.4, 0.005), (2.2, 1.4, 0.01), rotation_z=5)

    kit.sun((-6.0, -2.0, 3.0), energy=6.0, angle_degrees=1.5)
    kit.world(0.12, 1.0)
    kit.camera((2.2, -3.6, 1.6), (-0.3, 1.2, 0.9), lens=24.0)


def main():
    path, size = kit.arguments()
    build()
    kit.configure(path, size, engine="BLENDER_EEVEE", samples=32)
    kit.render(path)
    kit.write_camera_track(os.path.splitext(path)[0] + ".camera.json")


main()
