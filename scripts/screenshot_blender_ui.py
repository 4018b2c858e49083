# Takes a screenshot of Blender's UI with the add-on's panel open, for the README. Needs a
# display: run under a virtual one (Debian's xvfb):
# (an empty .blend as the file to open keeps the splash screen away):
# xvfb-run -s "-screen 0 1600x900x24" blender --factory-startup -noaudio EMPTY.blend --python \
#   scripts/screenshot_blender_ui.py -- --zip build/io_reactgan.zip --binary build/bin/reactgan \
#   --input FILE_A.bvh --out docs/images/blender_ui_generate.png
import argparse
import sys

import bpy

parser = argparse.ArgumentParser()
parser.add_argument("--zip", required=True)
parser.add_argument("--binary", required=True)
parser.add_argument("--input", required=True)
parser.add_argument("--out", required=True)
parser.add_argument("--frame", type=int, default=9)
args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:])


def setup():
    bpy.ops.preferences.addon_install(filepath=args.zip, overwrite=True)
    bpy.ops.preferences.addon_enable(module="io_reactgan")
    bpy.context.preferences.addons["io_reactgan"].preferences.binary_path = args.binary
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    bpy.ops.import_scene.reactgan(filepath=args.input)
    # The recorded B is the reactor: the reaction is baked onto it, starting where it stood.
    scene = bpy.context.scene
    scene.reactgan_actor = bpy.data.objects["A"]
    scene.reactgan_reactor = bpy.data.objects["B"]
    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == "VIEW_3D")
    with bpy.context.temp_override(window=window, area=area):
        bpy.ops.reactgan.generate()  # modal in the UI: it finishes from its timer
    space = area.spaces.active
    space.show_region_ui = True
    space.shading.type = "SOLID"
    space.overlay.show_floor = True
    # Blender 3.4 cannot switch the sidebar's tab from Python (4.x can:
    # Region.active_panel_category): show the panel in the tab that is open, "Tool".
    panel = bpy.types.REACTGAN_PT_generate
    bpy.utils.unregister_class(panel)
    panel.bl_category = "Tool"
    bpy.utils.register_class(panel)
    return 4.0  # let the reaction arrive and the UI redraw


def view_all():
    scene = bpy.context.scene
    scene.frame_set(args.frame)
    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == "VIEW_3D")
    region = next(r for r in area.regions if r.type == "WINDOW")
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.view3d.view_all()
    return None


def shoot():
    window = bpy.context.window_manager.windows[0]
    with bpy.context.temp_override(window=window):
        bpy.ops.screen.screenshot(filepath=args.out)
    print("screenshot", args.out)
    bpy.ops.wm.quit_blender()


steps = [setup, view_all, shoot]


def run_steps():
    step = steps.pop(0)
    delay = step()
    return (delay or 1.0) if steps else None


bpy.app.timers.register(run_steps, first_interval=2.0)
