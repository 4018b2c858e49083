# Show Mapping: what reactgan makes of an armature (which bone plays each of its 15 joints,
# found from the hierarchy and rest pose), from `reactgan rig --json` on the armature
# exported as FBX, shown in the panel so a user sees it before generating.
import json
import os
import subprocess
import tempfile

import bpy
from bpy.props import StringProperty

from . import importer, preferences, reactor as reactor_rig


def register_properties():
    bpy.types.WindowManager.reactgan_mapping = StringProperty(
        name="Mapping", description="reactgan rig --json for the armature last shown")


def unregister_properties():
    del bpy.types.WindowManager.reactgan_mapping


def rig_report(context, armature):
    """`reactgan rig --json` for the armature: a dict, or ReactganError with reactgan's message."""
    binary = preferences.binary(context)
    if binary is None:
        raise importer.ReactganError("reactgan binary not found: set its path in the add-on preferences")
    with tempfile.TemporaryDirectory(prefix="reactgan-rig-") as work:
        rig_file = os.path.join(work, armature.name.replace(os.sep, "_") + ".fbx")
        reactor_rig.export_rig(context, armature, rig_file)
        log_path = os.path.join(work, "rig.log")
        with open(log_path, "w+", encoding="utf-8") as log:
            # Output to a file, never a pipe nobody reads (see generate.py).
            done = subprocess.run([binary, "rig", rig_file, "--json"], stdout=log,
                                  stderr=subprocess.STDOUT, text=True, timeout=120)
            log.seek(0)
            output = log.read(1 << 20)
        if done.returncode != 0:
            lines = [line for line in output.strip().splitlines() if line.strip()]
            raise importer.ReactganError(lines[-1] if lines else "reactgan rig failed")
        return json.loads(output)


class REACTGAN_OT_show_mapping(bpy.types.Operator):
    """Show which bone of the armature plays each of reactgan's joints"""

    bl_idname = "reactgan.show_mapping"
    bl_label = "Show Mapping"

    def execute(self, context):
        scene = context.scene
        armature = scene.reactgan_reactor or scene.reactgan_actor
        if context.active_object is not None and context.active_object.type == "ARMATURE":
            armature = context.active_object
        if armature is None:
            self.report({"ERROR"}, "pick an armature (active, actor or reactor) first")
            return {"CANCELLED"}
        try:
            report = rig_report(context, armature)
        except (importer.ReactganError, subprocess.TimeoutExpired, ValueError) as error:
            context.window_manager.reactgan_status = f"error: {armature.name}: {error}"
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        report["armature"] = armature.name
        context.window_manager.reactgan_mapping = json.dumps(report)
        context.window_manager.reactgan_status = (
            f"{armature.name}: mapped by {report['mapped_by']}, {report['height_m']:.2f} m tall")
        return {"FINISHED"}


def draw_mapping(layout, context):
    text = context.window_manager.reactgan_mapping
    if not text:
        return
    report = json.loads(text)
    box = layout.box()
    box.label(text=f"{report['armature']}: pelvis {report['pelvis']}", icon="ARMATURE_DATA")
    sources = report.get("sources", {})
    for joint, bone in report["map"].items():
        row = box.row()
        row.label(text=joint)
        row.label(text=bone)
        # What decided it: the file's own declaration, its structure, names or your map.
        row.label(text=sources.get(joint, ""))
    for bone, follows in report.get("ik_targets", {}).items():
        box.label(text=f"IK bone {bone} moves with {follows}", icon="CON_KINEMATIC")
