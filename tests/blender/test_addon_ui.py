# Generate in Blender's real UI (under a virtual display): the operator must return at
# once (RUNNING_MODAL) and keep the interface running while reactgan works, then bring
# the reaction in. Run by run_blender_ui_test.sh under xvfb-run. No clock decides: the
# binary is a gate that starts reactgan only once a UI timer has fired after Generate
# returned (it creates --gate), so the reaction can only arrive if the UI kept running.
import argparse
import os
import sys

import bpy

parser = argparse.ArgumentParser()
for name in ("zip", "binary", "bvh", "gate"):
    parser.add_argument("--" + name, required=True)
args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:])
state = {"ticks": 0, "started": None, "result": None}


def finish(ok, message):
    print(("ok   " if ok else "FAIL ") + message, flush=True)
    os._exit(0 if ok else 1)  # quit_blender has no exit code


def start():
    bpy.ops.preferences.addon_install(filepath=args.zip, overwrite=True)
    bpy.ops.preferences.addon_enable(module="io_reactgan")
    bpy.context.preferences.addons["io_reactgan"].preferences.binary_path = args.binary
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    bpy.ops.import_scene.reactgan(filepath=args.bvh)
    bpy.context.scene.reactgan_actor = bpy.data.objects["A"]
    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == "VIEW_3D")
    with bpy.context.temp_override(window=window, area=area):
        state["result"] = bpy.ops.reactgan.generate("INVOKE_DEFAULT")
    # A blocking operator would have imported the reaction before returning.
    state["present_at_return"] = "A_reaction" in bpy.data.objects
    state["started"] = True
    return 0.05


def poll():
    state["ticks"] += 1  # a timer that keeps firing: the UI is not frozen
    if state["result"] != {"RUNNING_MODAL"}:
        finish(False, f"Generate returned {state['result']} instead of running in the background")
    if state["ticks"] == 1:
        open(args.gate, "w").close()  # only now may reactgan start
    if "A_reaction" in bpy.data.objects:
        status = bpy.context.window_manager.reactgan_status
        finish(not state["present_at_return"] and state["ticks"] >= 2,
               f"the UI kept running ({state['ticks']} timer ticks) while reactgan reacted; "
               f"A_reaction arrived ({status})")
    return 0.05


def run():
    if state["started"] is None:
        return start()
    return poll()


bpy.app.timers.register(run, first_interval=1.0)
