# tools/blender/install_addon.py — installs and enables the Charcoal add-on in the user's Blender, from
# wherever it is run (the add-on is found beside this script, not relative to the working directory):
#
#   blender -b --python-exit-code 1 --python /path/to/charcoal/tools/blender/install_addon.py
#
# With --python-exit-code, Blender exits with that code when the install or the enable fails (without it,
# Blender exits 0 whatever a script does).
import os
import sys

import bpy

addon = os.path.join(os.path.dirname(os.path.abspath(__file__)), "charcoal_blender.py")
if not os.path.isfile(addon):
    print(f"install_addon: {addon} does not exist", file=sys.stderr)
    sys.exit(1)
try:
    bpy.ops.preferences.addon_install(filepath=addon, overwrite=True)
    bpy.ops.preferences.addon_enable(module="charcoal_blender")
    # Blender saves no preferences into a config folder that does not exist yet (a fresh user's), and
    # says nothing: the add-on would be installed but not enabled at the next start.
    os.makedirs(bpy.utils.user_resource("CONFIG"), exist_ok=True)
    bpy.ops.wm.save_userpref()
except Exception as error:  # an operator's failure is a RuntimeError naming what went wrong
    print(f"install_addon: cannot install {addon}: {error}", file=sys.stderr)
    sys.exit(1)
print(f"install_addon: installed and enabled {addon}")
