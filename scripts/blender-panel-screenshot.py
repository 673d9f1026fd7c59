# scripts/blender-panel-screenshot.py — docs/images/blender_panel.png, the add-on's panel as Blender draws it.
# Blender needs a display for its UI: scripts/make-readme-images.sh runs this under Xvfb,
#
#   xvfb-run -s "-screen 0 1000x1100x24" blender EMPTY.blend --python scripts/blender-panel-screenshot.py -- OUT.png
#
# (a .blend on the command line: with none, Blender opens its splash screen over the window). The largest
# area becomes a Properties editor on the Render tab, scrolled down to the Charcoal panel; the steps run on
# timers because each needs the window redrawn after the one before.
import os
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools", "blender"))
import charcoal_blender  # noqa: E402  (found through the path above)

charcoal_blender.register()
out = sys.argv[sys.argv.index("--") + 1]
state = {}


def properties_area():
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    charcoal_blender.enable_passes(scene, bpy.context.view_layer)
    scene.charcoal.preset = "sepia-conte"
    window = bpy.context.window_manager.windows[0]
    area = max(window.screen.areas, key=lambda a: a.width * a.height)
    area.type = "PROPERTIES"
    state.update(window=window, area=area)
    window.cursor_warp(0, 0)  # no tooltip under the pointer


def render_tab():
    # The editor lists its tabs once it has drawn: on a loaded machine that can take more than the first
    # second, so the step waits for them rather than fail (it returns False until then).
    space = state["area"].spaces.active
    if "RENDER" not in {item.identifier for item in space.bl_rna.properties["context"].enum_items}:
        return False
    space.context = "RENDER"


def scroll_down():
    area = state["area"]
    region = next(r for r in area.regions if r.type == "WINDOW")
    with bpy.context.temp_override(window=state["window"], area=area, region=region):
        for _ in range(20):
            bpy.ops.view2d.scroll_down(page=True)


def shoot():
    with bpy.context.temp_override(window=state["window"], area=state["area"]):
        bpy.ops.screen.screenshot_area(filepath=out)
    bpy.ops.wm.quit_blender()


# Each step a second or more after the one before has done its work (a step returning False is tried again
# half a second later): the editor has to draw between them.
steps = [properties_area, render_tab, scroll_down, shoot]


def next_step():
    if steps[0]() is False:
        return 0.5
    steps.pop(0)
    return (1.5 if steps[0] is shoot else 1.0) if steps else None


bpy.app.timers.register(next_step, first_interval=1.0)
