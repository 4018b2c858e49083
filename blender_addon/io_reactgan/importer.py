# File > Import > Reactive interaction: a reactgan .glb/.gltf (both characters) or a BVH
# pair (clip_A.bvh and clip_B.bvh: pick either). Armatures come in named after the
# characters (A red, B blue, ground_truth green), with their actions; the scene's frame
# rate and range are set from the file.
import json
import os
import re
import struct

import bpy
from bpy.props import StringProperty
from bpy_extras.io_utils import ImportHelper

from . import compat, stickman


class ReactganError(Exception):
    """A problem the user can fix; its message goes to self.report."""


COLORS = {"A": stickman.RED, "B": stickman.BLUE, "ground_truth": stickman.GREEN}


def gltf_info(path):
    """reactgan's asset.extras.reactgan ({fps, frames, characters}) or {} for other files."""
    try:
        with open(path, "rb") as f:
            data = f.read()
        if data[:4] == b"glTF":
            length, kind = struct.unpack("<II", data[12:20])
            if kind != 0x4E4F534A:  # "JSON"
                raise ValueError("the first GLB chunk is not JSON")
            document = json.loads(data[20 : 20 + length])
        else:
            document = json.loads(data)
    except (OSError, ValueError, struct.error) as error:
        raise ReactganError(f"{path}: not a glTF file ({error})") from error
    return document.get("asset", {}).get("extras", {}).get("reactgan", {})


def bvh_frame_rate(path):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.strip().startswith("Frame Time:"):
                    return 1.0 / float(line.split(":", 1)[1])
    except (OSError, ValueError, ZeroDivisionError) as error:
        raise ReactganError(f"{path}: cannot read its frame time ({error})") from error
    raise ReactganError(f"{path}: not a BVH file (no 'Frame Time:' line)")


def set_scene_fps(scene, fps):
    scene.render.fps = max(1, round(fps))
    scene.render.fps_base = scene.render.fps / fps


def fit_scene_range(scene, armatures):
    ranges = [o.animation_data.action.frame_range for o in armatures
              if o.animation_data and o.animation_data.action]
    if ranges:
        scene.frame_start = int(min(r[0] for r in ranges))
        scene.frame_end = int(max(r[1] for r in ranges))


def remove_objects(objects):
    for obj in objects:
        if obj.name in bpy.data.objects:
            bpy.data.objects.remove(obj, do_unlink=True)


def _run_importer(call):
    """Runs a Blender import operator and returns the objects it made; on failure removes
    them and raises."""
    before = set(bpy.data.objects)
    try:
        result = call()
    except RuntimeError as error:
        remove_objects(set(bpy.data.objects) - before)
        raise ReactganError(str(error).strip().splitlines()[-1]) from error
    created = [o for o in bpy.data.objects if o not in before]
    if "FINISHED" not in result:
        remove_objects(created)
        raise ReactganError("the importer gave up")
    return created


def import_gltf(context, path):
    info = gltf_info(path)
    if "fps" in info:  # before importing: the glTF importer converts seconds with it
        set_scene_fps(context.scene, info["fps"])
    with compat.numpy_bool_alias():
        created = _run_importer(lambda: bpy.ops.import_scene.gltf(filepath=path))
    armatures = [o for o in created if o.type == "ARMATURE"]
    if not armatures:
        remove_objects(created)
        raise ReactganError(f"{path}: no skinned characters in it")
    return armatures


def bvh_pair(path):
    """clip_A.bvh -> [(clip_A.bvh, 'A'), (clip_B.bvh, 'B')] as far as they exist."""
    match = re.match(r"^(.*)_(A|B)\.bvh$", path, re.IGNORECASE)
    if not match:
        return [(path, os.path.splitext(os.path.basename(path))[0])]
    stem = match.group(1)
    return [(f"{stem}_{c}.bvh", c) for c in ("A", "B") if os.path.exists(f"{stem}_{c}.bvh")]


def import_bvh(context, path, name=None):
    """One BVH as an armature named `name` with a stickman. Returns (armature, objects)."""
    set_scene_fps(context.scene, bvh_frame_rate(path))
    with compat.bvh_open_mode():
        # reactgan's BVH files are Y-up, facing +Z: Blender's importer turns them Z-up.
        created = _run_importer(lambda: bpy.ops.import_anim.bvh(
            filepath=path, axis_forward="-Z", axis_up="Y", update_scene_fps=False,
            update_scene_duration=False))
    armature = next((o for o in created if o.type == "ARMATURE"), None)
    if armature is None:
        remove_objects(created)
        raise ReactganError(f"{path}: no skeleton in it")
    if name:
        armature.name = name
        armature.data.name = name
    created.append(stickman.add_stickman(armature, armature.name + "_stickman",
                                         COLORS.get(armature.name, stickman.BLUE)))
    return armature, created


def keep_character_b(before, armatures):
    """Of what an import made (the objects not in `before`), keeps B's armature and what
    hangs from it, and removes the rest (reactgan's files hold A again). Returns B's
    armature (None when the file has no B) and the objects kept."""
    created = [o for o in bpy.data.objects if o not in before]
    reaction = next((a for a in armatures if a.name.startswith("B")), None)
    keep = {reaction} | {o for o in created if o.parent == reaction} if reaction else set()
    remove_objects([o for o in created if o not in keep])
    return reaction, keep


def import_reaction(context, path):
    """Imports a reactgan file; returns the new armatures. Leaves nothing on failure."""
    if not os.path.isfile(path):
        raise ReactganError(f"{path}: no such file")
    extension = os.path.splitext(path)[1].lower()
    if extension in (".glb", ".gltf"):
        armatures = import_gltf(context, path)
    elif extension == ".bvh":
        armatures, created = [], []
        try:
            for file, name in bvh_pair(path):
                armature, objects = import_bvh(context, file, name)
                armatures.append(armature)
                created.extend(objects)
        except ReactganError:
            remove_objects(created)
            raise
    else:
        raise ReactganError(f"{path}: reactgan writes .glb, .gltf and .bvh files")
    fit_scene_range(context.scene, armatures)
    return armatures


class REACTGAN_OT_import(bpy.types.Operator, ImportHelper):
    """Import a reactgan interaction: both characters as armatures with their animation"""

    bl_idname = "import_scene.reactgan"
    bl_label = "Import Reactive Interaction"
    bl_options = {"REGISTER", "UNDO"}
    filter_glob: StringProperty(default="*.glb;*.gltf;*.bvh", options={"HIDDEN"})

    def execute(self, context):
        try:
            armatures = import_reaction(context, self.filepath)
        except ReactganError as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        names = ", ".join(a.name for a in armatures)
        self.report({"INFO"}, f"imported {names} (frames {context.scene.frame_start}-{context.scene.frame_end})")
        return {"FINISHED"}
