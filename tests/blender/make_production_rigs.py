"""Makes characters the way other tools make them, each a case the structural mapping used
to get wrong (issue 23), in Blender:

    blender -b --factory-startup --python make_production_rigs.py -- OUT_DIR

- mixamo_pivots.fbx: a Mixamo-style skeleton (mixamorig:Hips ...) written as a binary FBX
  whose bones carry their rest orientation in PreRotation, as Maya, 3ds Max and Mixamo's own
  downloads do (Lcl Rotation zero in the bind pose). Assimp reads these as $AssimpFbx$ helper
  nodes between the bones unless told to fold them. Blender's FBX exporter writes no pivots,
  so the file is Blender's export with each bone's rotation moved into PreRotation, through
  Blender's own FBX encoder (io_scene_fbx/encode_bin.py).
- ik_feet.fbx (and ik_feet.blend, with its constraints): a game rig whose feet and knee poles hang from the root bone, not from the
  shins; the shins are IK chains (constraints) onto them. Exported with Blender's default leaf
  bones, so each leg ends in a leaf (shin.L_end), as such rigs arrive.
- rigify_game.fbx and .glb: the rig Rigify generates from the Human meta-rig, its deform
  bones in one hierarchy (the upper arm's B-bone segments below the clavicle DEF-shoulder),
  exported deform-only.
- avatar_vrm1.vrm and avatar_vrm0.vrm: a glTF avatar whose bones have no telling names and
  whose feet have no toes (neither the structure nor the names can tell left from right),
  with the humanoid declared as VRM 1.0 (VRMC_vrm) and VRM 0.x (VRM) declare it.
"""
import json
import math
import os
import struct
import sys

import addon_utils
import bpy
from mathutils import Euler, Matrix, Vector

for path in addon_utils.paths():
    sys.path.append(os.path.join(path, "io_scene_fbx"))
import encode_bin  # noqa: E402  (Blender's own FBX writer)
import fbx2json  # noqa: E402  (and reader)

# A standing adult in a T-pose, metres, Blender's axes (-Y forward, +Z up): name, parent,
# head, tail. Mixamo's names, hierarchy and proportions.
MIXAMO = [
    ("Hips", None, (0, 0, 1.00), (0, 0, 1.10)),
    ("Spine", "Hips", (0, 0, 1.10), (0, 0, 1.22)),
    ("Spine1", "Spine", (0, 0, 1.22), (0, 0, 1.34)),
    ("Spine2", "Spine1", (0, 0, 1.34), (0, 0, 1.46)),
    ("Neck", "Spine2", (0, 0, 1.46), (0, 0, 1.56)),
    ("Head", "Neck", (0, 0, 1.56), (0, 0, 1.70)),
    ("HeadTop_End", "Head", (0, 0, 1.70), (0, 0, 1.80)),
]
for side, x in (("Left", 1), ("Right", -1)):
    MIXAMO += [
        (side + "Shoulder", "Spine2", (0.05 * x, 0, 1.42), (0.17 * x, 0, 1.42)),
        (side + "Arm", side + "Shoulder", (0.17 * x, 0, 1.42), (0.45 * x, 0, 1.42)),
        (side + "ForeArm", side + "Arm", (0.45 * x, 0, 1.42), (0.70 * x, 0, 1.42)),
        (side + "Hand", side + "ForeArm", (0.70 * x, 0, 1.42), (0.78 * x, 0, 1.42)),
        (side + "HandIndex1", side + "Hand", (0.78 * x, -0.02, 1.42), (0.84 * x, -0.02, 1.42)),
        (side + "HandPinky1", side + "Hand", (0.77 * x, 0.03, 1.42), (0.82 * x, 0.03, 1.42)),
        (side + "HandThumb1", side + "Hand", (0.74 * x, -0.04, 1.41), (0.78 * x, -0.07, 1.40)),
        (side + "UpLeg", "Hips", (0.10 * x, 0, 0.98), (0.10 * x, 0, 0.54)),
        (side + "Leg", side + "UpLeg", (0.10 * x, 0, 0.54), (0.10 * x, 0.01, 0.09)),
        (side + "Foot", side + "Leg", (0.10 * x, 0.01, 0.09), (0.10 * x, -0.10, 0.02)),
        (side + "ToeBase", side + "Foot", (0.10 * x, -0.10, 0.02), (0.10 * x, -0.17, 0.02)),
    ]


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def armature(name, bones, prefix=""):
    """An armature object from (name, parent, head, tail) rows, in edit mode and back."""
    data = bpy.data.armatures.new(name)
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    bpy.ops.object.mode_set(mode="EDIT")
    made = {}
    for bone, parent, head, tail in bones:
        edit = data.edit_bones.new(prefix + bone)
        edit.head, edit.tail = Vector(head), Vector(tail)
        if parent is not None:
            edit.parent = made[parent]
            edit.use_connect = (Vector(head) - made[parent].tail).length < 1e-6
        made[bone] = edit
    bpy.ops.object.mode_set(mode="OBJECT")
    return obj


def export_fbx(path, **options):
    bpy.ops.export_scene.fbx(filepath=path, use_selection=True, object_types={"ARMATURE"},
                             bake_anim=False, **options)


def export_glb(path):
    bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", use_selection=True,
                              export_animations=False)


# --- FBX with pre-rotations -----------------------------------------------------------------

def to_encoder(parsed):
    """fbx2json's parsed element as encode_bin's, property by property."""
    out = encode_bin.FBXElem(parsed.id)
    add = {b"C": out.add_bool, b"Y": out.add_int16, b"I": out.add_int32, b"L": out.add_int64,
           b"F": out.add_float32, b"D": out.add_float64, b"R": out.add_bytes,
           b"S": out.add_string, b"i": out.add_int32_array, b"l": out.add_int64_array,
           b"f": out.add_float32_array, b"d": out.add_float64_array, b"b": out.add_bool_array,
           b"c": out.add_byte_array}
    for value, kind in zip(parsed.props, parsed.props_type):
        add[bytes([kind])](value)
    for child in parsed.elems:
        out.elems.append(to_encoder(child))
    return out


def euler_matrix(degrees):
    return Euler([math.radians(a) for a in degrees], "XYZ").to_matrix()


def move_rotation_to_prerotation(model):
    """A LimbNode's Lcl Rotation becomes its PreRotation (Maya's joint orient): the same rest
    pose, with a zero animated rotation."""
    props = next(e for e in model.elems if e.id == b"Properties70")
    rotation = [e for e in props.elems if e.props[0] == b"Lcl Rotation"]
    degrees = list(rotation[0].props[4:7]) if rotation else [0.0, 0.0, 0.0]
    # Turn each bone a little about its own axis as well, as joint orients do, so that no
    # PreRotation is the identity.
    pre = (euler_matrix(degrees) @ Matrix.Rotation(math.radians(7), 3, "Y")).to_euler("XYZ")
    kept = [e for e in props.elems if e.props[0] not in (b"Lcl Rotation", b"PreRotation",
                                                           b"RotationActive")]

    def prop(name, kind, label, values, types):
        return fbx2json.FBXElem(b"P", [name, kind, label, b"A" if name.startswith(b"Lcl") else b""]
                                + values, b"SSSS" + types, [])
    kept.append(prop(b"RotationActive", b"bool", b"", [1], b"I"))
    kept.append(prop(b"PreRotation", b"Vector3D", b"Vector", [math.degrees(a) for a in pre],
                     b"DDD"))
    # The bone's own rotation undoes the extra turn: Pre * Lcl is the rest rotation.
    lcl = Matrix.Rotation(math.radians(-7), 3, "Y").to_euler("XYZ")
    kept.append(prop(b"Lcl Rotation", b"Lcl Rotation", b"", [math.degrees(a) for a in lcl],
                     b"DDD"))
    return props._replace(elems=kept)


def with_prerotations(element):
    if element.id == b"Model" and len(element.props) > 2 and element.props[2] == b"LimbNode":
        elems = [move_rotation_to_prerotation(element) if e.id == b"Properties70" else e
                 for e in element.elems]
        return element._replace(elems=elems)
    return element._replace(elems=[with_prerotations(e) for e in element.elems])


def make_mixamo_pivots(out_dir):
    reset()
    armature("Armature", MIXAMO, prefix="mixamorig:")
    plain = os.path.join(out_dir, "mixamo_plain.fbx")
    export_fbx(plain, add_leaf_bones=False)
    root, version = fbx2json.parse(plain)
    root = with_prerotations(root)
    encoded = encode_bin.FBXElem(b"")
    for child in root.elems:
        encoded.elems.append(to_encoder(child))
    encode_bin.write(os.path.join(out_dir, "mixamo_pivots.fbx"), encoded, version)
    os.remove(plain)


# --- IK feet hung from the root -------------------------------------------------------------

def ik_rig_bones():
    bones = [("root", None, (0, 0, 0), (0, -0.2, 0)),
             ("pelvis", "root", (0, 0, 1.00), (0, 0, 1.12)),
             ("spine_01", "pelvis", (0, 0, 1.12), (0, 0, 1.30)),
             ("spine_02", "spine_01", (0, 0, 1.30), (0, 0, 1.46)),
             ("neck", "spine_02", (0, 0, 1.46), (0, 0, 1.56)),
             ("head", "neck", (0, 0, 1.56), (0, 0, 1.78))]
    for side, x in (("L", 1), ("R", -1)):
        bones += [
            ("clavicle." + side, "spine_02", (0.04 * x, 0, 1.42), (0.17 * x, 0, 1.42)),
            ("upperarm." + side, "clavicle." + side, (0.17 * x, 0, 1.42), (0.45 * x, 0, 1.42)),
            ("lowerarm." + side, "upperarm." + side, (0.45 * x, 0, 1.42), (0.70 * x, 0, 1.42)),
            ("hand." + side, "lowerarm." + side, (0.70 * x, 0, 1.42), (0.79 * x, 0, 1.42)),
            ("finger_a." + side, "hand." + side, (0.79 * x, -0.02, 1.42), (0.85 * x, -0.02, 1.42)),
            ("finger_b." + side, "hand." + side, (0.78 * x, 0.03, 1.42), (0.83 * x, 0.03, 1.42)),
            ("thigh." + side, "pelvis", (0.10 * x, 0, 0.98), (0.10 * x, -0.01, 0.54)),
            ("shin." + side, "thigh." + side, (0.10 * x, -0.01, 0.54), (0.10 * x, 0.01, 0.09)),
            # The IK feet and the knees' poles hang from the root.
            ("foot." + side, "root", (0.10 * x, 0.01, 0.09), (0.10 * x, -0.12, 0.02)),
            ("toe." + side, "foot." + side, (0.10 * x, -0.12, 0.02), (0.10 * x, -0.19, 0.02)),
            ("knee_pole." + side, "root", (0.10 * x, -0.50, 0.54), (0.10 * x, -0.55, 0.54)),
        ]
    return bones


def make_ik_feet(out_dir):
    reset()
    obj = armature("GameRig", ik_rig_bones())
    bpy.ops.object.mode_set(mode="POSE")
    for side in ("L", "R"):
        ik = obj.pose.bones["shin." + side].constraints.new("IK")
        ik.target, ik.subtarget = obj, "foot." + side
        ik.pole_target, ik.pole_subtarget = obj, "knee_pole." + side
        ik.pole_angle = math.radians(-90)  # the knee bends towards the pole
        ik.chain_count = 2
    bpy.ops.object.mode_set(mode="OBJECT")
    export_fbx(os.path.join(out_dir, "ik_feet.fbx"))  # Blender's default: leaf bones added
    # The rig with its IK constraints, for the check that the IK drives the legs right.
    bpy.ops.wm.save_as_mainfile(filepath=os.path.join(out_dir, "ik_feet.blend"))


# --- A Rigify character as a game exports it ------------------------------------------------

def make_rigify_game(out_dir):
    """The rig Rigify generates from the Human meta-rig, its deform bones re-parented into
    one hierarchy as game exporters and Rigify's users do (each DEF- bone under its nearest
    DEF- ancestor; the upper arm under the clavicle DEF-shoulder), exported deform-only."""
    import addon_utils
    reset()
    addon_utils.enable("rigify", default_set=True)
    bpy.ops.object.armature_human_metarig_add()
    metarig = bpy.context.active_object
    bpy.ops.pose.rigify_generate()
    rig = next(o for o in bpy.data.objects if o.type == "ARMATURE" and o is not metarig)
    bpy.ops.object.mode_set(mode="OBJECT")
    bpy.ops.object.select_all(action="DESELECT")
    rig.select_set(True)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    bones = rig.data.edit_bones
    for bone in bones:
        if not bone.name.startswith("DEF-"):
            continue
        parent = bone.parent
        while parent is not None and not parent.name.startswith("DEF-"):
            parent = parent.parent
        bone.use_connect = False
        bone.parent = parent
    for side in ("L", "R"):
        bones["DEF-upper_arm." + side].parent = bones["DEF-shoulder." + side]
    bpy.ops.object.mode_set(mode="OBJECT")
    export_fbx(os.path.join(out_dir, "rigify_game.fbx"), use_armature_deform_only=True)
    bpy.ops.export_scene.gltf(filepath=os.path.join(out_dir, "rigify_game.glb"),
                              export_format="GLB", use_selection=True, export_def_bones=True,
                              export_animations=False)


# --- VRM avatars ------------------------------------------------------------------------------

VRM_BONES = {"Hips": "hips", "Spine": "spine", "Spine2": "chest", "Neck": "neck", "Head": "head",
             "LeftShoulder": "leftShoulder", "LeftArm": "leftUpperArm",
             "LeftForeArm": "leftLowerArm", "LeftHand": "leftHand",
             "RightShoulder": "rightShoulder", "RightArm": "rightUpperArm",
             "RightForeArm": "rightLowerArm", "RightHand": "rightHand",
             "LeftUpLeg": "leftUpperLeg", "LeftLeg": "leftLowerLeg", "LeftFoot": "leftFoot",
             "RightUpLeg": "rightUpperLeg", "RightLeg": "rightLowerLeg", "RightFoot": "rightFoot"}


def avatar_bones():
    """MIXAMO without fingers and toes, every bone named bone_NN (no side, no body part)."""
    kept = [b for b in MIXAMO
            if not any(part in b[0] for part in ("Index", "Pinky", "Thumb", "Toe", "HeadTop"))]
    names = {b[0]: "bone_%02d" % i for i, b in enumerate(kept)}
    return [(names[n], names.get(p), h, t) for n, p, h, t in kept], names


def read_glb(path):
    data = open(path, "rb").read()
    length = struct.unpack_from("<I", data, 12)[0]
    return json.loads(data[20:20 + length]), data[20 + length:]


def write_glb(path, gltf, rest):
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + rest
    with open(path, "wb") as out:
        out.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


def make_vrms(out_dir):
    reset()
    bones, names = avatar_bones()
    armature("Avatar", bones)
    plain = os.path.join(out_dir, "avatar.glb")
    export_glb(plain)
    gltf, rest = read_glb(plain)
    node = {n["name"]: i for i, n in enumerate(gltf["nodes"]) if "name" in n}
    declared = {vrm: node[names[bone]] for bone, vrm in VRM_BONES.items()}
    vrm1 = dict(gltf)
    vrm1["extensionsUsed"] = gltf.get("extensionsUsed", []) + ["VRMC_vrm"]
    vrm1["extensions"] = {"VRMC_vrm": {
        "specVersion": "1.0", "meta": {"name": "avatar", "authors": ["reactgan tests"],
                                       "licenseUrl": "https://vrm.dev/licenses/1.0/"},
        "humanoid": {"humanBones": {vrm: {"node": i} for vrm, i in declared.items()}}}}
    write_glb(os.path.join(out_dir, "avatar_vrm1.vrm"), vrm1, rest)
    vrm0 = dict(gltf)
    vrm0["extensionsUsed"] = gltf.get("extensionsUsed", []) + ["VRM"]
    vrm0["extensions"] = {"VRM": {
        "specVersion": "0.0", "meta": {"title": "avatar"},
        "humanoid": {"humanBones": [{"bone": vrm, "node": i, "useDefaultValues": True}
                                    for vrm, i in declared.items()]}}}
    write_glb(os.path.join(out_dir, "avatar_vrm0.vrm"), vrm0, rest)
    os.remove(plain)


def main():
    out_dir = sys.argv[sys.argv.index("--") + 1]
    os.makedirs(out_dir, exist_ok=True)
    make_mixamo_pivots(out_dir)
    make_ik_feet(out_dir)
    make_vrms(out_dir)
    make_rigify_game(out_dir)
    print("rigs written to", out_dir)


main()
