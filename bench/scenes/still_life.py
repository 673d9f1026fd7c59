# bench/scenes/still_life.py — the drawing benchmark's full-frame still life (bench/scenes/README.md): a
# floor and a wall filling the frame, Suzanne's face on a plinth, a sphere, a jar, a box and a ring lying on
# the floor, one sun casting shadows onto the floor and the wall. Cycles; passes Combined, Depth, Normal,
# UV, Position, IndexOB, IndexMA, Cryptomatte. Object indices: 1 floor, 2 wall (the ground); 3 and up the
# subject.
#
#   blender -b --factory-startup --python bench/scenes/still_life.py -- OUT.exr [960x540]
import math
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene_kit as kit  # noqa: E402


def build():
    kit.empty_scene()
    bpy.ops.mesh.primitive_plane_add(size=30.0, location=(0.0, 0.0, 0.0), calc_uvs=True)
    kit.finish(kit.active(), "Floor", kit.material("FloorBoards", (0.55, 0.5, 0.44)), 1)
    bpy.ops.mesh.primitive_plane_add(size=30.0, location=(0.0, 2.2, 0.0), rotation=(math.radians(90), 0, 0),
                                     calc_uvs=True)
    kit.finish(kit.active(), "Wall", kit.material("Plaster", (0.78, 0.76, 0.72)), 2)

    bpy.ops.mesh.primitive_cube_add(size=1.0, location=(0.15, 0.25, 0.35), scale=(0.9, 0.7, 0.7), calc_uvs=True)
    plinth = kit.finish(kit.active(), "Plinth", kit.material("Wood", (0.62, 0.5, 0.38)), 3)
    plinth.rotation_euler = (0.0, 0.0, math.radians(-8))

    bpy.ops.mesh.primitive_monkey_add(size=1.1, location=(0.15, 0.2, 1.13),
                                      rotation=(math.radians(-8), 0.0, math.radians(-18)), calc_uvs=True)
    suzanne = kit.finish(kit.active(), "Suzanne", kit.material("Stone", (0.75, 0.74, 0.72)), 4, smooth=True)
    suzanne.modifiers.new("Subdivision", "SUBSURF").levels = 2

    bpy.ops.mesh.primitive_uv_sphere_add(segments=64, ring_count=32, radius=0.55, location=(-1.45, -0.05, 0.55),
                                         calc_uvs=True)
    kit.finish(kit.active(), "Sphere", kit.material("Clay", (0.8, 0.78, 0.74)), 5, smooth=True)

    bpy.ops.mesh.primitive_cylinder_add(vertices=64, radius=0.32, depth=1.5, location=(1.55, 0.55, 0.75),
                                        calc_uvs=True)
    jar = kit.finish(kit.active(), "Jar", kit.material("Glaze", (0.7, 0.7, 0.72), roughness=0.4), 6,
                     smooth=True)
    bevel = jar.modifiers.new("Bevel", "BEVEL")
    bevel.width = 0.03
    bevel.segments = 3
    bevel.limit_method = "ANGLE"

    bpy.ops.mesh.primitive_cube_add(size=0.6, location=(-0.55, -1.05, 0.3), rotation=(0, 0, math.radians(32)),
                                    calc_uvs=True)
    kit.finish(kit.active(), "Box", kit.material("Card", (0.74, 0.7, 0.62)), 7)

    bpy.ops.mesh.primitive_torus_add(major_radius=0.32, minor_radius=0.1, location=(0.95, -1.1, 0.1),
                                     major_segments=64, minor_segments=24)
    kit.finish(kit.active(), "Ring", kit.material("Iron", (0.5, 0.5, 0.52), roughness=0.5), 8, smooth=True)

    kit.sun((-5.0, -2.5, 3.2), energy=3.0, angle_degrees=2.0)
    kit.world(0.05, 1.0)
    kit.camera((0.35, -6.2, 1.75), (0.0, 0.0, 0.75), lens=38.0)


def main():
    path, size = kit.arguments()
    build()
    kit.configure(path, size, engine="CYCLES", samples=32)
    kit.render(path)


main()
