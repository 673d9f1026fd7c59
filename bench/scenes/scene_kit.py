# bench/scenes/scene_kit.py — what the drawing benchmark's Blender scenes share (bench/scenes/README.md):
# an empty file, diffuse materials, objects with a pass index each, a camera aimed at a point, and the render
# settings and passes every scene writes. Imported by the scene scripts beside it, run as
#
#   blender -b --factory-startup --python bench/scenes/SCENE.py -- OUT.exr [WIDTHxHEIGHT]
import math
import os
import sys

import bpy
from mathutils import Vector


def arguments(default_size=(960, 540)):
    """OUT.exr and the size, from the arguments after '--'."""
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) not in (1, 2):
        sys.stderr.write("usage: blender -b --factory-startup --python SCENE.py -- OUT.exr [WIDTHxHEIGHT]\n")
        sys.exit(64)
    size = default_size
    if len(argv) == 2:
        width, height = argv[1].split("x")
        size = (int(width), int(height))
    return bpy.path.abspath(argv[0]), size


def empty_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


def material(name, colour, roughness=0.7, specular=0.15):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*colour, 1.0)
    bsdf.inputs["Roughness"].default_value = roughness
    bsdf.inputs["Specular"].default_value = specular
    m.pass_index = len(bpy.data.materials)
    return m


def finish(obj, name, mat, index, smooth=False):
    """Names the object, gives it its material and pass index (IndexOB), shades it smooth or flat."""
    obj.name = name
    obj.pass_index = index
    if obj.type == "MESH":
        obj.data.materials.append(mat)
        for polygon in obj.data.polygons:
            polygon.use_smooth = smooth
    return obj


def active():
    return bpy.context.active_object


def look_at(obj, target):
    direction = Vector(target) - obj.location
    obj.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()


def camera(location, target, lens=35.0):
    bpy.ops.object.camera_add(location=location)
    cam = active()
    cam.name = "Camera"
    cam.data.lens = lens
    look_at(cam, target)
    bpy.context.scene.camera = cam
    return cam


def sun(direction_from, energy=3.5, angle_degrees=2.0):
    """A sun shining from `direction_from` (a point the light comes from, towards the origin)."""
    bpy.ops.object.light_add(type="SUN", location=direction_from)
    light = active()
    light.name = "Sun"
    light.data.energy = energy
    light.data.angle = math.radians(angle_degrees)
    look_at(light, (0.0, 0.0, 0.0))
    return light


def world(grey, strength=1.0):
    w = bpy.data.worlds.new("World")
    w.use_nodes = True
    background = w.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (grey, grey, grey, 1.0)
    background.inputs["Strength"].default_value = strength
    bpy.context.scene.world = w


def configure(path, size, engine="CYCLES", samples=32, transparent=False):
    """The passes every scene writes: Combined, Depth, Normal, and per engine UV, Position, IndexOB and
    IndexMA (Cycles) or Cryptomatte's object and material layers (both)."""
    scene = bpy.context.scene
    scene.render.engine = engine
    scene.cycles.device = "CPU"
    scene.cycles.samples = samples
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
    scene.cycles.seed = 0
    scene.cycles.max_bounces = 4
    scene.eevee.taa_render_samples = samples
    scene.eevee.use_soft_shadows = True
    scene.eevee.use_gtao = True
    scene.eevee.shadow_cascade_size = "2048"
    scene.render.film_transparent = transparent
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.use_compositing = False
    scene.render.use_sequencer = False
    scene.view_settings.view_transform = "Standard"

    layer = scene.view_layers[0]
    layer.use_pass_combined = True
    layer.use_pass_z = True
    layer.use_pass_normal = True
    layer.use_pass_cryptomatte_object = True
    layer.use_pass_cryptomatte_material = True
    layer.pass_cryptomatte_depth = 2
    if engine == "CYCLES":
        layer.use_pass_uv = True
        layer.use_pass_position = True
        layer.use_pass_object_index = True
        layer.use_pass_material_index = True

    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR_MULTILAYER"
    settings.color_depth = "16"
    settings.exr_codec = "ZIP"
    scene.render.use_file_extension = False
    scene.render.filepath = path


def render(path):
    bpy.ops.render.render(write_still=True)
    print("scene: wrote %s with Blender %s" % (path, bpy.app.version_string))


def write_camera_track(path):
    """The camera beside the EXR, as the add-on writes it (docs/blender.md): EEVEE writes no camera."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "blender"))
    import charcoal_blender  # noqa: E402
    scene = bpy.context.scene
    charcoal_blender.write_camera_track(scene, [scene.frame_current], path)
