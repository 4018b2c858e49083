"""Reads retargeted glTF files back in Blender and compares each limb's and the spine's
direction with reactgan's own humanoid on the same clip.

    blender -b --factory-startup --python check_rig_directions.py -- \
        --humanoid humanoid.glb --case NAME RETARGETED.glb MAP.json [--case ...]

MAP.json is `reactgan rig RIG --json`'s report (its "map" names the rig joint playing each
of reactgan's joints). Prints "ok NAME ..." or "FAIL NAME ..." per case, then "N failures".
"""
import json
import math
import sys

import bpy
import numpy

# Blender 3.4's glTF importer uses np.bool, which NumPy 1.24 removed (as the add-on's
# compat.numpy_bool_alias works around).
if "bool" not in numpy.__dict__:
    numpy.bool = bool

LIMBS = [("left_shoulder", "left_elbow"), ("left_elbow", "left_hand"),
         ("right_shoulder", "right_elbow"), ("right_elbow", "right_hand"),
         ("left_hip", "left_knee"), ("left_knee", "left_foot"),
         ("right_hip", "right_knee"), ("right_knee", "right_foot")]


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:]
    humanoid = argv[argv.index("--humanoid") + 1]
    cases = []
    for i, word in enumerate(argv):
        if word == "--case":
            cases.append((argv[i + 1], argv[i + 2], argv[i + 3]))
    return humanoid, cases


def import_armatures(path):
    """The armatures a glTF file holds, by character (A, B): Blender names them after the
    file's character nodes."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    found = {}
    for obj in bpy.data.objects:
        if obj.type != "ARMATURE":
            continue
        character = obj.name[0] if obj.name[:1] in "AB" else None
        if character is None:
            parent = obj.parent
            while parent is not None and parent.name[:1] not in "AB":
                parent = parent.parent
            character = parent.name[0] if parent is not None else obj.name
        found[character] = obj
    return found


def sample(armature, bone_names, frames):
    """World head positions of the named bones at each frame."""
    out = []
    for frame in frames:
        bpy.context.scene.frame_set(frame)
        positions = {}
        for joint, bone in bone_names.items():
            pose_bone = armature.pose.bones.get(bone)
            if pose_bone is None:
                raise KeyError("no bone %s in %s" % (bone, armature.name))
            positions[joint] = armature.matrix_world @ pose_bone.head
        out.append(positions)
    return out


def directions(positions):
    """Per frame: each limb's direction and the pelvis-to-neck direction."""
    out = []
    for p in positions:
        d = {}
        for a, b in LIMBS:
            d[a + ">" + b] = (p[b] - p[a]).normalized()
        hips = (p["left_hip"] + p["right_hip"]) / 2
        d["spine"] = (p["neck"] - hips).normalized()
        out.append(d)
    return out


def humanoid_bones(armature, character):
    """reactgan's humanoid names its bones <character>_<joint>."""
    names = {}
    for bone in armature.pose.bones:
        joint = bone.name.split("_", 1)[1] if "_" in bone.name else bone.name
        names[joint] = bone.name
    return names


def frame_range(armature):
    action = armature.animation_data.action
    first, last = (int(round(x)) for x in action.frame_range)
    return list(range(first, last + 1, max(1, (last - first) // 40)))


def main():
    humanoid_path, cases = arguments()
    humanoid = import_armatures(humanoid_path)
    reference = {}
    for character, armature in humanoid.items():
        frames = frame_range(armature)
        joints = humanoid_bones(armature, character)
        wanted = {j: joints[j] for a, b in LIMBS for j in (a, b)}
        wanted["neck"] = joints["neck"]
        reference[character] = (frames, directions(sample(armature, wanted, frames)))
    failures = 0
    for name, path, report_path in cases:
        mapping = json.load(open(report_path))["map"]
        armatures = import_armatures(path)
        for character, (frames, expected) in sorted(reference.items()):
            armature = armatures.get(character)
            if armature is None:
                print("FAIL %s %s: no armature for character %s in %s" %
                      (name, character, character, sorted(armatures)))
                failures += 1
                continue
            # reactgan's glTF names each joint <character>_<the rig's name>.
            wanted = {j: character + "_" + mapping[j] for a, b in LIMBS for j in (a, b)}
            wanted["neck"] = character + "_" + mapping["neck"]
            got = directions(sample(armature, wanted, frames))
            per_part = {}
            for e, g in zip(expected, got):
                for part in e:
                    angle = math.degrees(e[part].angle(g[part], 0.0))
                    per_part.setdefault(part, []).append(angle)
            means = {part: sum(a) / len(a) for part, a in per_part.items()}
            mean = sum(means.values()) / len(means)
            worst_part = max(means, key=means.get)
            verdict = mean <= 5.0 and means[worst_part] <= 10.0
            failures += not verdict
            print("%s %s %s: mean %.2f deg, worst %s %.2f deg, spine %.2f deg" %
                  ("ok" if verdict else "FAIL", name, character, mean, worst_part,
                   means[worst_part], means["spine"]))
    print("%d failures" % failures)


main()
