# tools/blender/charcoal_blender.py — the Charcoal add-on for Blender 3.4 (docs/blender.md).
#
# A "Charcoal" panel in Properties > Render: one button enables the passes `charcoal composite` reads on the
# active view layer (Normal, UV, Z, and a transparent film so Combined.A is the coverage), the charcoal
# parameters and a preset, and one button that renders the animation's frames to multilayer EXRs and draws
# them with `charcoal composite` to the render output path, with Blender's progress. Headless too:
#
#   blender -b scene.blend --addons charcoal_blender --python-expr \
#       "import bpy; bpy.ops.charcoal.render_animation()"
#
# The drawing is made by the charcoal executable (its path is a setting), not re-implemented here: the
# add-on's frames are exactly `charcoal composite` of the same EXRs. Blender 3.4 writes no camera matrix
# into them, so the add-on writes the camera of every frame beside them (camera_track.json, passed as
# `--camera-track`): with "Dynamic paper" the page follows the scene as the camera moves.
import json
import os
import shlex
import subprocess

import bpy
from bpy.props import (BoolProperty, EnumProperty, FloatProperty, FloatVectorProperty, IntProperty,
                       PointerProperty, StringProperty)
from mathutils import Matrix

bl_info = {
    "name": "Charcoal",
    "author": "charcoal",
    "version": (1, 0, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Render > Charcoal",
    "description": "Draws the render in charcoal (Majumder & Gopi, NPAR 2002) with `charcoal composite`",
    "category": "Render",
}

# (property, flag, default, min, max, description): charcoal's own defaults and ranges
# (include/charcoal/params.h), so a property left alone passes no flag and the preset, or charcoal's
# default, decides.
FLOAT_PARAMS = [
    ("ambient", "ambient", 0.1, 0.0, 1.0, "ambient term added to the Lambert intensity"),
    ("oversaturation", "oversaturation", 1.5, 0.1, 4.0, "> 1 whitens the lit side (closure)"),
    ("alpha", "alpha", 2.0, 0.1, 8.0, "exponent of the contrast enhancement"),
    ("ratio", "ratio", 0.6, 0.0, 1.0, "smudge: 0 the sharp tone, 1 the grain alone"),
    ("grain_size", "grain-size", 3.5, 0.5, 16.0, "the grain's wavelength, pixels of a 1080-line image"),
    ("tooth", "tooth", 0.45, 0.0, 1.0, "how much the paper's tooth decides where the ink lands"),
    ("abstraction", "abstraction", 8.0, 0.0, 32.0, "edge-aware blur of the shading, pixels of 1080 lines"),
    ("paper_scale", "paper-scale", 1.5, 0.05, 64.0, "paper tiles over the image height"),
    ("paper_relief", "paper-relief", 0.6, 0.0, 4.0, "height of the paper's relief"),
    # The drawing (docs/drawing.md): the key, the lines, the marks, the ground.
    ("exposure", "exposure", 0.0, -16.0, 16.0, "stops on the render's light before the key"),
    ("line_weight", "line-weight", 1.0, 0.0, 2.0, "the lines' darkness (0: no lines)"),
    ("line_width", "line-width", 6.0, 0.5, 16.0, "the lines' width in the darks, pixels of 1080 lines"),
    ("marks", "marks", 1.0, 0.0, 1.0, "how much of the tone is laid in directional marks"),
    ("stroke_angle", "stroke-angle", 45.0, -180.0, 180.0, "the strokes' angle on screen, degrees"),
    ("stroke_spacing", "stroke-spacing", 10.0, 2.0, 32.0, "the strokes' spacing, pixels of 1080 lines"),
    ("stroke_length", "stroke-length", 80.0, 4.0, 128.0, "the strokes' length, pixels of 1080 lines"),
    ("stroke_follow", "stroke-follow", 0.8, 0.0, 1.0, "how much the strokes follow the form"),
    ("stroke_planes", "stroke-planes", 1.0, 0.0, 1.0, "how much the ground's strokes run with its planes"),
    ("stroke_wrap", "stroke-wrap", 0.0, 0.0, 1.0, "how much the subject's strokes wrap round its forms"),
    ("ground_lift", "ground-lift", 0.45, 0.0, 1.0, "how much lighter and looser the ground is drawn"),
    ("ground_tone", "ground-tone", 0.2, 0.0, 1.0, "how dark the ground's lights are drawn (a toned page)"),
    ("vignette", "vignette", 1.0, 0.0, 2.0, "how far in from the frame's edges the ground is left unfinished"),
    ("contact", "contact", 1.0, 0.0, 3.0, "how dark the accents are where an object meets the ground"),
    ("ground_shadow", "ground-shadow", 1.0, 0.0, 2.0, "how dark the shadow set under an object on bare paper"),
    ("form_shadows", "form-shadows", 1.0, 0.0, 1.0, "how much form shadows are held at a half-tone"),
]
COLOR_PARAMS = [
    ("ink_color", "ink-color", (0.0, 0.0, 0.0), "colour of full charcoal (sRGB)"),
    ("paper_color", "paper-color", (1.0, 1.0, 1.0), "colour of bare paper (sRGB)"),
]
BUILTIN_PRESETS = ["", "sepia-conte", "ingres", "toned-paper", "white-chalk"]


def _float_property(name, default, low, high, description):
    return FloatProperty(name=name.replace("_", " ").title(), default=default, min=low, max=high,
                         description=description)


class CharcoalSettings(bpy.types.PropertyGroup):
    __annotations__ = {
        "executable": StringProperty(name="Charcoal", default="charcoal", subtype="FILE_PATH",
                                     description="the charcoal executable (on PATH, or a path)"),
        "preset": StringProperty(name="Preset", default="",
                                 description="a built-in preset (" + ", ".join(BUILTIN_PRESETS[1:]) +
                                 ") or a preset JSON file; the parameters you change override it"),
        "gbuffer_path": StringProperty(name="G-buffers", default="//charcoal_gbuffer/", subtype="DIR_PATH",
                                       description="where the multilayer EXRs charcoal reads are rendered"),
        "gbuffer_precision": EnumProperty(
            name="G-buffer Precision",
            items=[("half", "Half Beauty", "the beauty (Combined) in half float; Blender writes the data "
                    "passes (Depth, Normal, UV, Position) in full float whatever this says, so only the "
                    "beauty's 4 channels shrink"),
                   ("full", "Full Float", "the beauty in full float too, for a beauty brighter than half float's "
                    "65504 or a compositor that wants float")],
            default="half",
            description="how the G-buffer EXRs store the beauty: half float draws the same within 1/255 and "
            "writes smaller files"),
        "output_format": EnumProperty(name="Format", items=[("png", "PNG", "8-bit sRGB"),
                                                            ("exr", "OpenEXR", "linear half float")],
                                      default="png"),
        "paper": EnumProperty(name="Paper", items=[("drawn", "Drawn", "the drawing on its paper"),
                                                   ("none", "None (ink layer)",
                                                    "the ink alone with alpha, to lay over a plate")],
                              default="drawn"),
        "seed": IntProperty(name="Seed", default=1, min=0, description="seed of the noise and paper"),
        "dynamic_paper": BoolProperty(name="Dynamic Paper", default=False,
                                      description="the page moves with the scene as the camera pans, dollies "
                                      "and rolls, following the paper anchor (off: the page is fixed to the "
                                      "screen)"),
        "paper_anchor": FloatVectorProperty(name="Paper Anchor", subtype="XYZ", size=3, default=(0.0, 0.0, 0.0),
                                            description="the world point the page stays under with dynamic "
                                            "paper: in front of the camera in every frame"),
        "extra": StringProperty(name="Extra flags", default="",
                                description="more charcoal composite flags, as on its command line"),
    }
    for _name, _flag, _default, _low, _high, _description in FLOAT_PARAMS:
        __annotations__[_name] = _float_property(_name, _default, _low, _high, _description)
    for _name, _flag, _default, _description in COLOR_PARAMS:
        __annotations__[_name] = FloatVectorProperty(name=_name.replace("_", " ").title(), subtype="COLOR_GAMMA",
                                                     size=3, min=0.0, max=1.0, default=_default,
                                                     description=_description)
    del _name, _flag, _default, _description, _low, _high


def composite_flags(settings):
    """The charcoal flags of the settings: only the parameters set by hand, so a preset keeps the rest."""
    flags = []
    if settings.preset:
        flags += ["--preset", bpy.path.abspath(settings.preset) if settings.preset.endswith(".json")
                  else settings.preset]
    for name, flag, _, _, _, _ in FLOAT_PARAMS:
        if settings.is_property_set(name):
            flags += ["--" + flag, "%.9g" % getattr(settings, name)]
    for name, flag, _, _ in COLOR_PARAMS:
        if settings.is_property_set(name):
            flags += ["--" + flag, ",".join("%.9g" % v for v in getattr(settings, name))]
    if settings.is_property_set("seed"):
        flags += ["--seed", str(settings.seed)]
    if settings.paper == "none":
        flags += ["--paper", "none"]
    return flags + shlex.split(settings.extra)


def output_pattern(scene, extension):
    """Blender's output path as charcoal's frame pattern: '#'s where Blender puts the frame (4 digits at the
    end when the path has none)."""
    path = bpy.path.abspath(scene.render.filepath)
    directory, name = os.path.split(path)
    if "#" not in name:
        name += "####"
    return os.path.join(directory, name + "." + extension)


def gbuffer_pattern(settings):
    return os.path.join(bpy.path.abspath(settings.gbuffer_path), "gbuffer.####.exr")


def camera_track_path(settings):
    return os.path.join(bpy.path.abspath(settings.gbuffer_path), "camera_track.json")


# Blender's camera looks down -Z with +Y up; OpenEXR's camera space looks down +Z.
FLIP_Z = Matrix.Diagonal((1.0, 1.0, -1.0, 1.0))
# Blender's clip space (x right, y up, [-1, 1]) to OpenEXR's NDC: (0, 0) top-left, (1, 1) bottom-right.
CLIP_TO_NDC = Matrix(((0.5, 0.0, 0.0, 0.5), (0.0, -0.5, 0.0, 0.5), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0)))


def openexr_numbers(matrix):
    """A column-vector mathutils Matrix as OpenEXR stores it: the row-vector matrix (its transpose), row by
    row."""
    return [matrix[row][column] for column in range(4) for row in range(4)]


def camera_track(scene, frames):
    """The scene camera's worldToCamera and worldToNDC at each frame, in OpenEXR's conventions, as
    `charcoal composite --camera-track` reads them (docs/composite.md). The projection is Blender's own for
    the render's resolution and pixel aspect (sensor fit and lens shift included)."""
    render = scene.render
    width = max(1, round(render.resolution_x * render.resolution_percentage / 100))
    height = max(1, round(render.resolution_y * render.resolution_percentage / 100))
    current = scene.frame_current
    entries = []
    try:
        for frame in frames:
            scene.frame_set(frame)
            camera = scene.camera
            if camera is None:
                raise RuntimeError("frame %d has no scene camera" % frame)
            depsgraph = bpy.context.evaluated_depsgraph_get()
            world_to_camera = camera.matrix_world.inverted()
            projection = camera.calc_matrix_camera(depsgraph, x=width, y=height,
                                                   scale_x=render.pixel_aspect_x, scale_y=render.pixel_aspect_y)
            entries.append({"frame": frame,
                            "worldToCamera": openexr_numbers(FLIP_Z @ world_to_camera),
                            "worldToNDC": openexr_numbers(CLIP_TO_NDC @ projection @ world_to_camera)})
    finally:
        scene.frame_set(current)
    return {"charcoal_camera_track": 1,
            "source": "Blender %s, scene '%s'" % (bpy.app.version_string, scene.name),
            "frames": entries}


def write_camera_track(scene, frames, path):
    """Written whole then renamed, so charcoal never reads half a track; made before anything is written, so
    a frame without a camera leaves no file."""
    track = camera_track(scene, frames)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    temporary = path + ".tmp-%d" % os.getpid()
    try:
        with open(temporary, "w") as out:
            json.dump(track, out, indent=1)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise


def camera_flags(settings):
    """The camera track, and dynamic paper in Blender's Z-up world when it is on."""
    flags = ["--camera-track", camera_track_path(settings)]
    if settings.dynamic_paper:
        flags += ["--dynamic-paper", "--paper-anchor", ",".join("%.9g" % v for v in settings.paper_anchor),
                  "--paper-up", "0,0,1"]
    return flags


def enable_passes(scene, view_layer):
    """What charcoal composite reads from a Blender render; returns warnings for what cannot be enabled."""
    view_layer.use_pass_combined = True
    view_layer.use_pass_normal = True
    view_layer.use_pass_z = True
    view_layer.use_pass_uv = True  # a Cycles pass: EEVEE has none
    scene.render.film_transparent = True  # Combined.A is then the coverage
    if scene.render.engine != "CYCLES":
        return ["the UV pass exists only in Cycles: with %s the grain is anchored on the positions the depth "
                "and the camera give, so it stays on the surfaces but does not follow their UV mapping "
                "(Render Engine: Cycles draws it in UV)" % scene.render.engine]
    return []


class CHARCOAL_OT_enable_passes(bpy.types.Operator):
    """Enable the passes charcoal needs on the active view layer (Normal, UV, Z, transparent film)"""
    bl_idname = "charcoal.enable_passes"
    bl_label = "Enable Charcoal Passes"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        for warning in enable_passes(context.scene, context.view_layer):
            self.report({"WARNING"}, warning)
        self.report({"INFO"}, "charcoal: passes Normal, UV, Z and a transparent film enabled on '%s'" %
                    context.view_layer.name)
        return {"FINISHED"}


class CHARCOAL_OT_render_animation(bpy.types.Operator):
    """Render the animation's frames and draw them in charcoal to the output path"""
    bl_idname = "charcoal.render_animation"
    bl_label = "Render Charcoal Animation"

    def execute(self, context):
        scene = context.scene
        settings = scene.charcoal
        for warning in enable_passes(scene, context.view_layer):
            self.report({"WARNING"}, warning)
        frames = "%d-%d" % (scene.frame_start, scene.frame_end)
        if scene.frame_step != 1:
            frames += "x%d" % scene.frame_step
        gbuffers = gbuffer_pattern(settings)
        output = output_pattern(scene, settings.output_format)
        try:
            for warning in self.render_gbuffers(scene, gbuffers, settings.gbuffer_precision):
                self.report({"WARNING"}, warning)
            write_camera_track(scene, range(scene.frame_start, scene.frame_end + 1, scene.frame_step),
                               camera_track_path(settings))
        except (RuntimeError, OSError) as error:
            self.report({"ERROR"}, "charcoal: rendering the G-buffers failed: %s" % error)
            return {"CANCELLED"}
        command = [bpy.path.abspath(settings.executable), "composite", gbuffers, "--frames", frames, "-o", output,
                   "--progress", "lines", *camera_flags(settings), *composite_flags(settings)]
        print("charcoal: " + " ".join(shlex.quote(word) for word in command), flush=True)
        code, errors = self.run_with_progress(context, command)
        if code != 0:
            self.report({"ERROR"}, "charcoal composite exited with %d: %s" % (code, errors.strip()))
            return {"CANCELLED"}
        self.report({"INFO"}, "charcoal: drew frames %s to %s" % (frames, output))
        return {"FINISHED"}

    @staticmethod
    def render_gbuffers(scene, pattern, precision):
        """Blender's own animation render, to multilayer EXRs; the user's output settings are restored. Returns
        the warnings to report.
        `precision` "half": the beauty in half float (Blender 3.4 keeps its data passes in float at either
        depth); "full": everything in float."""
        render = scene.render
        image = render.image_settings
        saved = (render.filepath, render.use_file_extension, image.file_format, image.color_depth,
                 image.exr_codec)
        warnings = []
        # A Blender built without OpenImageDenoise (Debian's) has no denoiser to offer, and Cycles then fails
        # the render ("Build without OpenImageDenoiser") when denoising is on, as it is in a new scene: the
        # G-buffers are rendered without it (the drawing's grain and marks are its own noise) and the
        # setting restored.
        suspend_denoising = (render.engine == "CYCLES" and scene.cycles.use_denoising and
                             not scene.cycles.bl_rna.properties["denoiser"].enum_items)
        if suspend_denoising:
            scene.cycles.use_denoising = False
            warnings.append("this Blender has no denoiser (it was built without OpenImageDenoise): the "
                            "G-buffers are rendered without denoising")
        try:
            os.makedirs(os.path.dirname(pattern), exist_ok=True)
            render.filepath = pattern
            render.use_file_extension = False
            image.file_format = "OPEN_EXR_MULTILAYER"
            image.color_depth = "16" if precision == "half" else "32"
            image.exr_codec = "ZIP"
            bpy.ops.render.render(animation=True)
        finally:
            (render.filepath, render.use_file_extension, image.file_format, image.color_depth,
             image.exr_codec) = saved
            if suspend_denoising:
                scene.cycles.use_denoising = True
        return warnings

    @staticmethod
    def run_with_progress(context, command):
        """Runs charcoal, feeding its `progress: N%` lines to Blender's progress (and the console)."""
        window_manager = context.window_manager
        window_manager.progress_begin(0, 100)
        try:
            process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                       stdin=subprocess.DEVNULL)
            for line in process.stdout:
                print(line, end="", flush=True)
                if line.startswith("progress: "):
                    window_manager.progress_update(int(line.split()[1].rstrip("%")))
            errors = process.stderr.read()
            if errors:
                print(errors, end="", flush=True)
            return process.wait(), errors
        except OSError as error:
            return 127, "cannot run '%s': %s (set the Charcoal executable in the panel)" % (command[0], error)
        finally:
            window_manager.progress_end()


class CHARCOAL_PT_panel(bpy.types.Panel):
    bl_label = "Charcoal"
    bl_idname = "CHARCOAL_PT_panel"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.charcoal
        layout.use_property_split = True
        layout.operator(CHARCOAL_OT_enable_passes.bl_idname, icon="RENDERLAYERS")
        layout.prop(settings, "executable")
        layout.prop(settings, "preset")
        column = layout.column(align=True)
        for name, _, _, _, _, _ in FLOAT_PARAMS:
            column.prop(settings, name)
        for name, _, _, _ in COLOR_PARAMS:
            layout.prop(settings, name)
        layout.prop(settings, "seed")
        layout.prop(settings, "paper")
        layout.prop(settings, "dynamic_paper")
        row = layout.row()
        row.enabled = settings.dynamic_paper
        row.prop(settings, "paper_anchor")
        layout.prop(settings, "output_format")
        layout.prop(settings, "gbuffer_path")
        layout.prop(settings, "gbuffer_precision")
        layout.prop(settings, "extra")
        layout.operator(CHARCOAL_OT_render_animation.bl_idname, icon="RENDER_ANIMATION")


CLASSES = (CharcoalSettings, CHARCOAL_OT_enable_passes, CHARCOAL_OT_render_animation, CHARCOAL_PT_panel)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.charcoal = PointerProperty(type=CharcoalSettings)


def unregister():
    del bpy.types.Scene.charcoal
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
