# tests/data/blender/make_fixture.py — writes tests/data/blender/cycles_multilayer.exr, a real multilayer EXR
# G-buffer rendered by Blender's Cycles, for the composite tests (issue 3: "A real multilayer EXR written by
# Blender (Cycles, passes Combined, Depth, Normal, UV) composites with no flags").
#
#   blender -b --factory-startup --python tests/data/blender/make_fixture.py -- OUT.exr
#
# Blender is not needed to build or run charcoal: here it only regenerates this file (README.md here).
# The scene is built from nothing: a smooth UV sphere and a smooth, subdivided Suzanne (both with the UV map
# their primitive operator makes), a cube, a sun, a camera; Cycles on the CPU, 16 samples, no denoising,
# transparent film (so Combined.A is coverage), passes Combined, Z, Normal, UV, 160x120, OpenEXR multilayer,
# half float, ZIP.
import math
import sys

import bpy
from mathutils import Vector


def arguments():
    """OUT.exr, and the engine: CYCLES (the default), or BLENDER_EEVEE for eevee_multilayer.exr."""
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) not in (1, 2) or (len(argv) == 2 and argv[1] not in ("CYCLES", "BLENDER_EEVEE")):
        sys.stderr.write("usage: blender -b --factory-startup --python make_fixture.py -- OUT.exr "
                         "[CYCLES|BLENDER_EEVEE]\n")
        sys.exit(64)
    return bpy.path.abspath(argv[0]), argv[1] if len(argv) == 2 else "CYCLES"


def material(name, colour):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*colour, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.6
    bsdf.inputs["Specular"].default_value = 0.2
    return m


def smooth(obj):
    for polygon in obj.data.polygons:
        polygon.use_smooth = True


def look_at(obj, target):
    direction = Vector(target) - obj.location
    obj.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()


def build_scene():
    # An empty file: no default cube, camera or light.
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene

    bpy.ops.mesh.primitive_uv_sphere_add(segments=48, ring_count=24, radius=1.0, location=(-1.25, 0.3, 1.0),
                                         calc_uvs=True)
    sphere = bpy.context.active_object
    sphere.name = "Sphere"
    smooth(sphere)
    sphere.data.materials.append(material("Clay", (0.8, 0.75, 0.7)))

    bpy.ops.mesh.primitive_monkey_add(size=1.6, location=(1.25, 0.2, 1.05), rotation=(0.0, 0.0, math.radians(20)),
                                      calc_uvs=True)
    suzanne = bpy.context.active_object
    suzanne.name = "Suzanne"
    suzanne.modifiers.new("Subdivision", "SUBSURF").levels = 2
    smooth(suzanne)
    suzanne.data.materials.append(material("Stone", (0.6, 0.6, 0.65)))

    bpy.ops.mesh.primitive_cube_add(size=0.8, location=(0.05, -0.9, 0.4), rotation=(0.0, 0.0, math.radians(35)),
                                    calc_uvs=True)
    cube = bpy.context.active_object
    cube.name = "Cube"
    cube.data.materials.append(material("Wood", (0.7, 0.55, 0.4)))

    bpy.ops.object.light_add(type="SUN", location=(4.0, -3.0, 6.0))
    sun = bpy.context.active_object
    sun.name = "Sun"
    sun.data.energy = 4.0
    sun.data.angle = math.radians(3)
    look_at(sun, (0.0, 0.0, 0.0))

    bpy.ops.object.camera_add(location=(0.4, -5.6, 2.4))
    camera = bpy.context.active_object
    camera.name = "Camera"
    camera.data.lens = 35
    look_at(camera, (0.0, 0.0, 0.85))
    scene.camera = camera

    # A dim world: some fill light in the shadows; the film is transparent, so it is not seen.
    world = bpy.data.worlds.new("World")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.05, 0.05, 0.05, 1.0)
    scene.world = world
    return scene


def configure(scene, path, engine):
    scene.render.engine = engine  # EEVEE has no UV pass: use_pass_uv below is Cycles' alone
    scene.eevee.taa_render_samples = 16
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.seed = 0
    scene.render.film_transparent = True
    scene.render.resolution_x = 160
    scene.render.resolution_y = 120
    scene.render.resolution_percentage = 100
    scene.render.use_compositing = False
    scene.render.use_sequencer = False

    layer = scene.view_layers[0]
    layer.use_pass_combined = True
    layer.use_pass_z = True
    layer.use_pass_normal = True
    layer.use_pass_uv = True

    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR_MULTILAYER"
    settings.color_depth = "16"  # "Float (Half)": Blender keeps the data passes (Depth, Normal, UV) float
    settings.exr_codec = "ZIP"
    scene.render.use_file_extension = False
    scene.render.filepath = path


def main():
    path, engine = arguments()
    scene = build_scene()
    configure(scene, path, engine)
    bpy.ops.render.render(write_still=True)
    print("make_fixture: wrote %s with Blender %s (%s), view layer '%s'" %
          (path, bpy.app.version_string, engine, scene.view_layers[0].name))


main()
