# tests/blender/test_blender_addon.py — the Charcoal add-on (tools/blender/charcoal_blender.py) in a real,
# headless Blender 3.4:
#
#   blender -b --factory-startup --python-exit-code 1 --python test_blender_addon.py -- CHARCOAL ADDON_DIR WORK
#
# On a scene built here (a cube, a sphere moving over 3 frames, a sun, a camera; Cycles, 8 samples, 96x72),
# with none of charcoal's passes enabled: the add-on registers its panel, enables the passes, renders the 3
# frames and draws them with a preset and a parameter changed by hand; its frames must be byte-identical to
# `charcoal composite` of the EXRs it rendered with the same flags, those EXRs must carry the UV pass (the
# grain on the surfaces, not on depth), the user's output settings must be as they were, and charcoal's
# error (a bad flag) must come back as the operator's. The camera track it writes must project the scene's
# points where Blender does; with dynamic paper (the camera dollies and rolls) its frames must again be
# `charcoal composite`'s with the track, and differ from the fixed page's. The G-buffer precision: half (the
# default) stores the beauty in half float and the data passes in float, full stores all in float, and the
# two draw within 1/255. With denoising on in a Blender that has no denoiser, the add-on still renders.
import filecmp
import json
import math
import os
import subprocess
import sys

import bpy
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_test_kit import check, fail, look_at  # noqa: E402 (beside this script)


def build_scene(work):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    bpy.ops.mesh.primitive_cube_add(size=1.2, location=(0.9, 0.0, 0.6), rotation=(0, 0, math.radians(30)))
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.7, location=(-0.9, 0.0, 0.7), calc_uvs=True)
    sphere = bpy.context.active_object
    for polygon in sphere.data.polygons:
        polygon.use_smooth = True
    for frame, x in ((1, -1.1), (3, -0.6)):  # it moves, so the frames differ
        sphere.location.x = x
        sphere.keyframe_insert("location", frame=frame)
    bpy.ops.object.light_add(type="SUN", location=(3, -3, 5))
    look_at(bpy.context.active_object, (0, 0, 0))
    bpy.ops.object.camera_add(location=(0.0, -4.5, 2.0))
    camera = bpy.context.active_object
    look_at(camera, (0, 0, 0.6))
    camera.keyframe_insert("location", frame=1)
    camera.keyframe_insert("rotation_euler", frame=1)
    camera.location = (0.0, -3.8, 1.7)  # a dolly in and a roll: the page has something to follow
    look_at(camera, (0, 0, 0.6))
    camera.rotation_euler.rotate_axis("Z", math.radians(12))
    camera.keyframe_insert("location", frame=3)
    camera.keyframe_insert("rotation_euler", frame=3)
    scene.camera = camera
    scene.frame_start, scene.frame_end = 1, 3
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 8
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.render.resolution_x, scene.render.resolution_y = 96, 72
    scene.render.resolution_percentage = 100
    scene.render.filepath = os.path.join(work, "out", "shot_")
    layer = bpy.context.view_layer
    check(not layer.use_pass_normal and not layer.use_pass_uv, "a factory scene already has the passes")
    return scene


def row_vector_product(point, numbers):
    """(x, y, z, 1) times OpenEXR's row-vector matrix, given row by row; then divided by w."""
    p = (point[0], point[1], point[2], 1.0)
    out = [sum(p[row] * numbers[row * 4 + column] for row in range(4)) for column in range(4)]
    return [out[0] / out[3], out[1] / out[3], out[2] / out[3]], out


def check_camera_track(scene, path):
    """Every frame's worldToNDC puts the scene's points where Blender's own projection does, and its
    worldToCamera is OpenEXR's camera space: +x right, +y up, +z the distance along the view."""
    check(os.path.exists(path), "the add-on wrote no camera track " + path)
    with open(path) as f:
        track = json.load(f)
    check(track["charcoal_camera_track"] == 1 and [e["frame"] for e in track["frames"]] == [1, 2, 3],
          "camera track: %s" % track)
    points = [Vector((0.9, 0.0, 0.6)), Vector((-0.9, 0.3, 1.2)), Vector((0.2, -0.5, 0.0))]
    for entry in track["frames"]:
        scene.frame_set(entry["frame"])
        for point in points:
            expected = world_to_camera_view(scene, scene.camera, point)  # x right, y up in [0, 1]; z depth
            ndc, _ = row_vector_product(point, entry["worldToNDC"])
            check(abs(ndc[0] - expected.x) < 1e-4 and abs(ndc[1] - (1.0 - expected.y)) < 1e-4,
                  "frame %d: the track puts %s at NDC %s, Blender at %s" % (entry["frame"], point, ndc, expected))
            camera_point, _ = row_vector_product(point, entry["worldToCamera"])
            check(abs(camera_point[2] - expected.z) < 1e-4, "frame %d: camera z %s, depth %s" %
                  (entry["frame"], camera_point[2], expected.z))
            check((camera_point[0] > 0) == (expected.x > 0.5) and (camera_point[1] > 0) == (expected.y > 0.5),
                  "frame %d: camera space is not +x right, +y up" % entry["frame"])
    scene.frame_set(1)


def exr_channel_types(path):
    """{channel name: "uint" | "half" | "float"} from an OpenEXR file's header (single-part, as Blender
    writes it): the attributes after the magic and version, each a name, a type name, a size and its bytes;
    "channels" holds, per channel, its name, a pixel type and 12 bytes of flags and sampling."""
    with open(path, "rb") as f:
        data = f.read(65536)
    at, types = 8, {}
    while data[at] != 0:
        end = data.index(b"\0", at)
        name = data[at:end].decode()
        at = data.index(b"\0", end + 1) + 1
        size = int.from_bytes(data[at:at + 4], "little")
        value = data[at + 4:at + 4 + size]
        at += 4 + size
        if name == "channels":
            k = 0
            while value[k] != 0:
                end = value.index(b"\0", k)
                types[value[k:end].decode()] = ("uint", "half", "float")[int.from_bytes(value[end + 1:end + 5],
                                                                                         "little")]
                k = end + 17
    return types


def check_precision(scene, charcoal, work):
    """The G-buffer precision: "half" (the default) writes the beauty in half float and Blender's data passes
    in float; "full" writes everything in float; the two draw within 1/255 of each other."""
    settings = scene.charcoal
    half = exr_channel_types(os.path.join(work, "gb", "gbuffer.0001.exr"))
    combined = half.get("ViewLayer.Combined.R")
    check(combined == "half", "half precision: Combined is %s" % combined)
    for data_pass in ("ViewLayer.Depth.Z", "ViewLayer.Normal.X", "ViewLayer.UV.U"):
        check(half.get(data_pass) == "float", "half precision: %s is %s, not float" % (data_pass, half.get(data_pass)))
    half_size = os.path.getsize(os.path.join(work, "gb", "gbuffer.0001.exr"))
    settings.gbuffer_precision = "full"
    settings.gbuffer_path = os.path.join(work, "gb_full") + os.sep
    scene.frame_end = 1
    # Denoising on, as in a new scene: a Blender without a denoiser (Debian's has no OpenImageDenoise)
    # would fail the render; the add-on renders without it and puts the setting back.
    scene.cycles.use_denoising = True
    try:
        check(bpy.ops.charcoal.render_animation() == {"FINISHED"},
              "render_animation at full precision, denoising on, did not finish")
        check(scene.cycles.use_denoising, "the scene's denoising setting was not restored")
    finally:
        scene.cycles.use_denoising = False
        scene.frame_end = 3
        settings.gbuffer_precision = "half"
        settings.gbuffer_path = os.path.join(work, "gb") + os.sep
    full_exr = os.path.join(work, "gb_full", "gbuffer.0001.exr")
    full = exr_channel_types(full_exr)
    check(all(kind == "float" for kind in full.values()), "full precision: not every channel is float: %s" % full)
    check(half_size < os.path.getsize(full_exr), "the half-float EXR (%d bytes) is not smaller than the full one "
          "(%d)" % (half_size, os.path.getsize(full_exr)))
    # The same frame drawn from each: within 1/255 (the drawing's 8 bits; the beauty's half float rounds its
    # luminance by 2^-11 of itself).
    drawn = []
    for name, exr in (("half", os.path.join(work, "gb", "gbuffer.0001.exr")), ("full", full_exr)):
        out = os.path.join(work, "precision_%s.png" % name)
        done = subprocess.run([charcoal, "composite", exr, "-o", out, "--progress", "none",
                               "--preset", "sepia-conte", "--ratio", "0.5"], capture_output=True, text=True,
                              timeout=120)
        check(done.returncode == 0, "charcoal composite of the %s EXR failed: %s" % (name, done.stderr))
        drawn.append(out)
    done = subprocess.run([charcoal, "diff", drawn[0], drawn[1], "--fail", "0.0040", "--warn", "0.0040"],
                          capture_output=True, text=True, timeout=60)
    print(done.stdout, flush=True)
    check(done.returncode == 0, "half and full precision draw more than 1/255 apart: " + done.stdout)


def check_dynamic_paper(scene, charcoal, work):
    """With dynamic paper the add-on's frames are charcoal composite's with its track, and not the fixed
    page's."""
    settings = scene.charcoal
    fixed = [open(os.path.join(work, "out", "shot_%04d.png" % f), "rb").read() for f in (1, 3)]
    settings.dynamic_paper = True
    settings.paper_anchor = (0.0, 0.0, 0.6)
    check(bpy.ops.charcoal.render_animation() == {"FINISHED"}, "render_animation with dynamic paper did not finish")
    reference = os.path.join(work, "reference_dynamic", "shot_####.png")
    done = subprocess.run([charcoal, "composite", os.path.join(work, "gb", "gbuffer.####.exr"), "--frames", "1-3",
                           "-o", reference, "--progress", "none", "--camera-track",
                           os.path.join(work, "gb", "camera_track.json"), "--dynamic-paper", "--paper-anchor",
                           "0,0,0.6", "--paper-up", "0,0,1", "--preset", "sepia-conte", "--ratio", "0.5"],
                          capture_output=True, text=True, timeout=120)
    check(done.returncode == 0, "charcoal composite with the camera track failed: " + done.stderr)
    check("dynamic paper" in done.stdout and "camera from the track" in done.stdout, done.stdout)
    for frame, still in zip((1, 3), fixed):
        ours = os.path.join(work, "out", "shot_%04d.png" % frame)
        check(filecmp.cmp(ours, reference.replace("####", "%04d" % frame), shallow=False),
              "dynamic paper: frame %d differs from charcoal composite's" % frame)
        check(open(ours, "rb").read() != still, "dynamic paper: frame %d is the fixed page's" % frame)
    settings.dynamic_paper = False


def main():
    charcoal, addon_dir, work = sys.argv[sys.argv.index("--") + 1:]
    os.makedirs(work, exist_ok=True)
    sys.path.insert(0, addon_dir)
    import charcoal_blender
    charcoal_blender.register()
    check(hasattr(bpy.types, "CHARCOAL_PT_panel"), "the add-on registered no panel")
    check(charcoal_blender.CHARCOAL_PT_panel.bl_context == "render", "the panel is not in the render properties")

    scene = build_scene(work)
    settings = scene.charcoal
    settings.executable = charcoal
    settings.gbuffer_path = os.path.join(work, "gb") + os.sep
    settings.preset = "sepia-conte"
    settings.ratio = 0.5  # set by hand: passed as --ratio over the preset
    check(charcoal_blender.composite_flags(settings) == ["--preset", "sepia-conte", "--ratio", "0.5"],
          "flags: %s" % charcoal_blender.composite_flags(settings))

    check(bpy.ops.charcoal.enable_passes() == {"FINISHED"}, "enable_passes did not finish")
    layer = bpy.context.view_layer
    check(layer.use_pass_normal and layer.use_pass_uv and layer.use_pass_z and scene.render.film_transparent,
          "enable_passes left a pass off")
    check(bpy.ops.charcoal.render_animation() == {"FINISHED"}, "render_animation did not finish")
    check(scene.render.image_settings.file_format == "PNG" and scene.render.filepath.endswith("shot_"),
          "the user's output settings were not restored")

    reference = os.path.join(work, "reference", "shot_####.png")
    done = subprocess.run([charcoal, "composite", os.path.join(work, "gb", "gbuffer.####.exr"), "--frames", "1-3",
                           "-o", reference, "--progress", "none", "--preset", "sepia-conte", "--ratio", "0.5"],
                          capture_output=True, text=True, timeout=120)
    check(done.returncode == 0, "charcoal composite of the add-on's EXRs failed: " + done.stderr)
    check("blender profile" in done.stdout and "depth+fov" not in done.stdout,
          "the EXRs are not a Blender G-buffer with its UV pass: " + done.stdout)
    for frame in (1, 2, 3):
        ours = os.path.join(work, "out", "shot_%04d.png" % frame)
        check(os.path.exists(ours), "the add-on wrote no " + ours)
        check(filecmp.cmp(ours, reference.replace("####", "%04d" % frame), shallow=False),
              "frame %d differs from charcoal composite's" % frame)
    check(not filecmp.cmp(os.path.join(work, "out", "shot_0001.png"), os.path.join(work, "out", "shot_0003.png"),
                          shallow=False), "frames 1 and 3 are the same: the animation was not rendered")

    check_precision(scene, charcoal, work)
    check_camera_track(scene, os.path.join(work, "gb", "camera_track.json"))
    check_dynamic_paper(scene, charcoal, work)

    # charcoal's own error reaches Blender: an operator reporting ERROR raises in a script.
    settings.extra = "--alpha 99"
    try:
        bpy.ops.charcoal.render_animation()
        fail("render_animation with --alpha 99 did not fail")
    except RuntimeError as error:
        check("charcoal composite exited with 64" in str(error) and "alpha" in str(error), str(error))
    print("PASS: 3 frames byte-identical to charcoal composite of the add-on's EXRs", flush=True)


main()
