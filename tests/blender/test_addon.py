# The add-on in real Blender, headless: installed from its zip and enabled as a user's
# Blender would, then import, Generate and every error path.
# blender -b --factory-startup -noaudio --python-exit-code 1 --python test_addon.py -- \
#   --zip io_reactgan.zip --binary reactgan --work DIR --glb X.glb --bvh X_A.bvh --reference R.json
import argparse
import json
import math
import os
import sys

import bpy
from mathutils import Vector

parser = argparse.ArgumentParser()
for name in ("zip", "binary", "work", "glb", "bvh", "reference", "shake_glb", "shake_rigify_glb",
             "sampler_model", "sampled_reference", "lively_reference"):
    parser.add_argument("--" + name, required=True)
parser.add_argument("--frames", type=int, required=True)
args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:])

failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.preferences.addon_enable(module="io_reactgan")
    prefs = bpy.context.preferences.addons["io_reactgan"].preferences
    prefs.binary_path = args.binary
    return prefs


def armatures():
    return sorted((o for o in bpy.data.objects if o.type == "ARMATURE"), key=lambda o: o.name)


def distance_to_cli(armature, reference, start):
    """The mean distance (m) of the armature's B_ bone heads from a CLI reaction's B (SBU's
    +Y up), frame by frame from start; and how many joints were compared."""
    total, count = 0.0, 0
    for frame, pose in enumerate(reference["b"]):
        bpy.context.scene.frame_set(start + frame)
        for j, name in enumerate(reference["joint_names"]):
            p = armature.matrix_world @ armature.pose.bones["B_" + name].head
            total += (Vector((p.x, p.z, -p.y)) - Vector(pose[3 * j:3 * j + 3])).length
            count += 1
    return total / max(count, 1), count


def movement_cm(frames):
    """How far B moves: the mean over frames and joints of each joint's distance from its
    place in the first frame (eval's movement), in cm."""
    first = frames[0]
    total = sum(math.dist(frame[3 * j:3 * j + 3], first[3 * j:3 * j + 3])
                for frame in frames for j in range(len(first) // 3))
    return 100 * total / (len(frames) * (len(first) // 3))


# Installed from the zip, like "Install add-on" in the preferences.
bpy.ops.preferences.addon_install(filepath=args.zip, overwrite=True)
bpy.ops.preferences.addon_enable(module="io_reactgan")
check("io_reactgan" in bpy.context.preferences.addons, "the add-on installs from its zip and enables")
check(hasattr(bpy.types, "REACTGAN_PT_generate"), "the Generate panel is registered")

# --- Import a real reactgan .glb of an SBU sequence.
reset()
result = bpy.ops.import_scene.reactgan(filepath=args.glb)
check(result == {"FINISHED"}, f"importing {os.path.basename(args.glb)} finishes")
names = [o.name for o in armatures()]
check(names == ["A", "B"], f"two armatures named A and B (got {names})")
for armature in armatures():
    check(len(armature.data.bones) == 16, f"{armature.name} has 16 bones ({len(armature.data.bones)})")
    action = armature.animation_data.action
    first, last = action.frame_range
    check(round(last - first) + 1 == args.frames, f"{armature.name}'s action spans {args.frames} frames ({first}-{last})")
    meshes = [c for c in armature.children if c.type == "MESH"]
    check(len(meshes) == 1, f"{armature.name} has its stickman mesh")
    color = meshes[0].material_slots[0].material.diffuse_color if meshes and meshes[0].material_slots else None
    # A red, B blue, as the file's materials say.
    reddish = color is not None and color[0] > color[2]
    check(reddish == (armature.name == "A"),
          f"{armature.name}'s stickman is {'red' if armature.name == 'A' else 'blue'} ({tuple(color) if color else None})")
check(bpy.context.scene.render.fps == 15, f"scene fps set from the file ({bpy.context.scene.render.fps})")
check(bpy.context.scene.frame_end - bpy.context.scene.frame_start + 1 == args.frames, "scene frame range set from the file")

# --- Import a BVH pair (pick A; B comes too).
reset()
result = bpy.ops.import_scene.reactgan(filepath=args.bvh)
check(result == {"FINISHED"}, "importing a BVH pair finishes")
names = [o.name for o in armatures()]
check(names == ["A", "B"], f"the pair comes in as A and B (got {names})")
for armature in armatures():
    check(len(armature.data.bones) == 16, f"{armature.name} (BVH) has 16 bones")
    check(any(c.type == "MESH" and c.modifiers.get("Armature") for c in armature.children),
          f"{armature.name} (BVH) has a stickman skinned to it")

# --- Generate on an armature imported from a reactgan BVH.
reset()
bpy.ops.import_scene.reactgan(filepath=args.bvh)
actor = bpy.data.objects["A"]
for obj in [bpy.data.objects["B"], *bpy.data.objects["B"].children]:
    bpy.data.objects.remove(obj, do_unlink=True)
before = set(bpy.data.objects)
bpy.context.scene.reactgan_actor = actor
result = bpy.ops.reactgan.generate()
status = bpy.context.window_manager.reactgan_status
check(result == {"FINISHED"}, f"Generate finishes ({status})")
reaction = bpy.data.objects.get("A_reaction")
check(reaction is not None and reaction.type == "ARMATURE", "Generate adds the armature A_reaction")
new = [o.name for o in bpy.data.objects if o not in before]
check(sorted(new) == ["A_reaction", "A_reaction_stickman"], f"and nothing else ({new})")
if reaction is not None:
    # Its motion is the reaction the CLI gives for the same input (react --input A.bvh).
    with open(args.reference) as f:
        reference = json.load(f)
    start = int(reaction.animation_data.action.frame_range[0])
    check(start == int(actor.animation_data.action.frame_range[0]), "the reaction starts with the actor")
    mean, count = distance_to_cli(reaction, reference, start)
    check(count == 15 * len(reference["b"]), f"all 15 joints compared over {len(reference['b'])} frames")
    check(mean < 0.03, f"mean joint distance to the CLI's reaction {mean * 1000:.1f} mm (< 30 mm: the IK's error)")

# --- Reaction "Lively": the shipped models/sbu-lively, named as react --model sbu-lively
# names it; its B moves further than the Close one's.
reset()
bpy.ops.import_scene.reactgan(filepath=args.bvh)
actor = bpy.data.objects["A"]
for obj in [bpy.data.objects["B"], *bpy.data.objects["B"].children]:
    bpy.data.objects.remove(obj, do_unlink=True)
bpy.context.scene.reactgan_actor = actor
bpy.context.scene.reactgan_reaction = "LIVELY"
result = bpy.ops.reactgan.generate()
status = bpy.context.window_manager.reactgan_status
lively = bpy.data.objects.get("A_reaction")
check(result == {"FINISHED"} and lively is not None, f"Generate with Reaction Lively finishes ({status})")
if lively is not None:
    with open(args.lively_reference) as f:
        lively_reference = json.load(f)
    with open(args.reference) as f:
        close_reference = json.load(f)
    mean, _ = distance_to_cli(lively, lively_reference, int(lively.animation_data.action.frame_range[0]))
    check(mean < 0.03, f"Lively is the CLI's react --model sbu-lively ({mean * 1000:.1f} mm apart)")
    close_moves, lively_moves = movement_cm(close_reference["b"]), movement_cm(lively_reference["b"])
    # On this kick (s01s02/03/002, whose first skeleton kicks; measured 2026-12-22) 13.3 cm
    # against 8.2.
    check(lively_moves > close_moves + 1.0,
          f"Lively's B moves further than Close's ({lively_moves:.1f} cm against {close_moves:.1f})")

# --- Generate for every action: one batch call, one reaction per action of the actor.
reset()
bpy.ops.import_scene.reactgan(filepath=args.bvh)
actor = bpy.data.objects["A"]
for obj in [bpy.data.objects["B"], *bpy.data.objects["B"].children]:
    bpy.data.objects.remove(obj, do_unlink=True)
first = actor.animation_data.action
second = first.copy()
second.name = "kick again"  # any name: the files are numbered
second.use_fake_user = True  # kept in the file as a user keeps a library of actions
# The BVH pair's B action is left behind without users when B is deleted: not the actor's.
for curve in second.fcurves:  # the same kick, 10 frames later
    for key in curve.keyframe_points:
        for point in (key.co, key.handle_left, key.handle_right):
            point.x += 10
scene = bpy.context.scene
scene.reactgan_actor = actor
scene.reactgan_every_action = True
result = bpy.ops.reactgan.generate()
status = bpy.context.window_manager.reactgan_status
check(result == {"FINISHED"} and "2 reactions" in status, f"Every action makes two reactions ({status})")
one = bpy.data.objects.get(f"A_{first.name}_reaction")
two = bpy.data.objects.get("A_kick again_reaction")
check(one is not None and two is not None, "one armature per action, named after it")
check(actor.animation_data.action == first, "the actor keeps its own action")
if one is not None and two is not None:
    start_one = int(one.animation_data.action.frame_range[0])
    start_two = int(two.animation_data.action.frame_range[0])
    check(start_two - start_one == 10, f"each starts with its action ({start_one}, {start_two})")
    # The same motion reacts the same: frame for frame, 10 frames apart.
    worst = 0.0
    for frame in range(0, args.frames, 3):
        scene.frame_set(start_one + frame)
        a = [(one.matrix_world @ b.head).copy() for b in one.pose.bones]
        scene.frame_set(start_two + frame)
        b = [(two.matrix_world @ b.head).copy() for b in two.pose.bones]
        worst = max(worst, max((x - y).length for x, y in zip(a, b)))
    check(worst < 0.002, f"the two reactions agree frame for frame (worst {worst * 1000:.2f} mm)")
scene.reactgan_every_action = False

# --- Variations: a model with a sampler gives K different reactions, each its own armature,
# variation k being the CLI's sample k (react --samples 3 --seed 2).
reset()
bpy.ops.import_scene.reactgan(filepath=args.bvh)
actor = bpy.data.objects["A"]
for obj in [bpy.data.objects["B"], *bpy.data.objects["B"].children]:
    bpy.data.objects.remove(obj, do_unlink=True)
scene = bpy.context.scene  # reset() makes a new scene
scene.reactgan_actor = actor
scene.reactgan_model = args.sampler_model
scene.reactgan_variations = 3
scene.reactgan_seed = 2
result = bpy.ops.reactgan.generate()
status = bpy.context.window_manager.reactgan_status
check(result == {"FINISHED"} and "3 reactions" in status, f"Variations 3 makes three reactions ({status})")
variations = [bpy.data.objects.get(f"A_reaction_{k}") for k in (1, 2, 3)]
check(all(v is not None for v in variations), "one armature per variation, A_reaction_1 to _3")
if all(v is not None for v in variations):
    start = int(actor.animation_data.action.frame_range[0])
    check(all(int(v.animation_data.action.frame_range[0]) == start for v in variations),
          "each variation starts with the actor")
    poses = []
    for v in variations:
        pose = []
        for frame in range(0, args.frames, 3):
            scene.frame_set(start + frame)
            pose += [(v.matrix_world @ b.head).copy() for b in v.pose.bones]
        poses.append(pose)
    apart = min(max((x - y).length for x, y in zip(poses[i], poses[j])) for i, j in ((0, 1), (0, 2), (1, 2)))
    check(apart > 0.02, f"the variations differ from each other (every pair by up to {apart * 100:.1f} cm or more)")
    with open(args.sampled_reference) as f:
        reference = json.load(f)
    mean, _ = distance_to_cli(variations[1], reference, start)
    check(mean < 0.03, f"variation 2 is the CLI's sample 2 ({mean * 1000:.1f} mm apart)")
# With no Model folder, Variations take the shipped sampler (models/sbu-sampler).
scene.reactgan_model = ""
result = bpy.ops.reactgan.generate()
status = bpy.context.window_manager.reactgan_status
check(result == {"FINISHED"} and "3 reactions" in status,
      f"Variations 3 with no Model folder uses the shipped sampler ({status})")
scene.reactgan_variations = 1

# --- Generate onto the reactor's own character: an imported SBU handshake, A acting and B
# reacting on its own rig; then a Mixamo-named rig standing where B stood.
def heads(armature, names):
    return {n: armature.matrix_world @ armature.pose.bones[n].head for n in names if n in armature.pose.bones}


def closest_hands(actor, reactor, actor_hands, reactor_hands, first, last):
    best = 1e9
    for frame in range(first, last + 1):
        bpy.context.scene.frame_set(frame)
        a, b = heads(actor, actor_hands), heads(reactor, reactor_hands)
        best = min([best] + [(p - q).length for p in a.values() for q in b.values()])
    return best


def generate_on_reactor(actor, reactor, hands, label, actor_hands=("A_left_hand", "A_right_hand")):
    first = int(actor.animation_data.action.frame_range[0])
    last = int(actor.animation_data.action.frame_range[1])
    bpy.context.scene.frame_set(first)
    stood = heads(reactor, [b.name for b in reactor.pose.bones])
    previous = reactor.animation_data.action if reactor.animation_data else None
    objects_before = sorted(o.name for o in bpy.data.objects)
    bpy.context.scene.reactgan_actor = actor
    bpy.context.scene.reactgan_reactor = reactor
    result = bpy.ops.reactgan.generate()
    status = bpy.context.window_manager.reactgan_status
    check(result == {"FINISHED"}, f"{label}: Generate with a reactor finishes ({status})")
    action = reactor.animation_data.action if reactor.animation_data else None
    check(action is not None and action.name.startswith(reactor.name + "_reaction"),
          f"{label}: the reactor gets a new action named after it ({action.name if action else None})")
    if previous is not None:
        check(previous.name in bpy.data.actions and previous != action,
              f"{label}: its previous action {previous.name} stays in the file")
    check(sorted(o.name for o in bpy.data.objects) == objects_before,
          f"{label}: no new objects (the reaction is on the reactor itself)")
    if action is None:
        return
    bpy.context.scene.frame_set(first)
    now = heads(reactor, list(stood))
    drift = max((now[n] - stood[n]).length for n in stood)
    check(drift < 0.02, f"{label}: the reactor starts within 2 cm of where it stood ({drift * 100:.1f} cm)")
    at_start = closest_hands(actor, reactor, list(actor_hands), hands, first, first)
    approach = closest_hands(actor, reactor, list(actor_hands), hands, first, last)
    # The shipped model brings the hands within the contact solver's reach (on by default in
    # the panel), which makes them meet.
    check(approach < 0.15,
          f"{label}: its hand comes within 15 cm of the actor's ({at_start * 100:.1f} cm at the "
          f"start, {approach * 100:.1f} cm at the closest)")


reset()
bpy.ops.import_scene.reactgan(filepath=args.shake_glb)
generate_on_reactor(bpy.data.objects["A"], bpy.data.objects["B"], ["B_left_hand", "B_right_hand"],
                    "reactgan's rig")

# A Mixamo-named rig whose rest pose is B's first pose (no action of its own).
reset()
bpy.ops.import_scene.reactgan(filepath=args.shake_glb)
recorded_b = bpy.data.objects["B"]
bpy.context.scene.frame_set(int(recorded_b.animation_data.action.frame_range[0]))
joint = {n: recorded_b.matrix_world @ recorded_b.pose.bones["B_" + n].head for n in
         ("pelvis", "torso", "neck", "head", "left_shoulder", "left_elbow", "left_hand", "right_shoulder",
          "right_elbow", "right_hand", "left_hip", "left_knee", "left_foot", "right_hip", "right_knee",
          "right_foot")}
for obj in [recorded_b, *recorded_b.children]:
    bpy.data.objects.remove(obj, do_unlink=True)
forward = (joint["head"] - joint["neck"]).normalized().cross(joint["left_shoulder"] - joint["right_shoulder"]).normalized()
mixamo_bones = [  # name, head, tail (or child joint), parent
    ("Hips", joint["pelvis"], joint["torso"], None),
    ("Spine", joint["torso"], joint["torso"].lerp(joint["neck"], 0.33), "Hips"),
    ("Spine1", joint["torso"].lerp(joint["neck"], 0.33), joint["torso"].lerp(joint["neck"], 0.66), "Spine"),
    ("Spine2", joint["torso"].lerp(joint["neck"], 0.66), joint["neck"], "Spine1"),
    ("Neck", joint["neck"], joint["head"], "Spine2"),
    ("Head", joint["head"], joint["head"] + (joint["head"] - joint["neck"]) * 0.5, "Neck"),
]
for side, Side in (("left", "Left"), ("right", "Right")):
    mixamo_bones += [
        (Side + "Shoulder", joint["neck"].lerp(joint[side + "_shoulder"], 0.3), joint[side + "_shoulder"], "Spine2"),
        (Side + "Arm", joint[side + "_shoulder"], joint[side + "_elbow"], Side + "Shoulder"),
        (Side + "ForeArm", joint[side + "_elbow"], joint[side + "_hand"], Side + "Arm"),
        (Side + "Hand", joint[side + "_hand"], joint[side + "_hand"] + (joint[side + "_hand"] - joint[side + "_elbow"]) * 0.3, Side + "ForeArm"),
        (Side + "UpLeg", joint[side + "_hip"], joint[side + "_knee"], "Hips"),
        (Side + "Leg", joint[side + "_knee"], joint[side + "_foot"], Side + "UpLeg"),
        (Side + "Foot", joint[side + "_foot"], joint[side + "_foot"] + forward * 0.12, Side + "Leg"),
    ]
data = bpy.data.armatures.new("mixamo")
mixamo = bpy.data.objects.new("Mixamo", data)
bpy.context.scene.collection.objects.link(mixamo)
bpy.context.view_layer.objects.active = mixamo
bpy.ops.object.mode_set(mode="EDIT")
for name, head, tail, parent in mixamo_bones:
    bone = data.edit_bones.new("mixamorig:" + name)
    bone.head, bone.tail = head, tail
    if parent:
        bone.parent = data.edit_bones["mixamorig:" + parent]
bpy.ops.object.mode_set(mode="OBJECT")
generate_on_reactor(bpy.data.objects["A"], mixamo, ["mixamorig:LeftHand", "mixamorig:RightHand"],
                    "a Mixamo-named rig")

# Rigify: the handshake on Blender's own Human meta-rig (no bone called head or neck; a
# six-bone spine), the actor and the reactor both Rigify armatures.
reset()
bpy.ops.import_scene.reactgan(filepath=args.shake_rigify_glb)
generate_on_reactor(bpy.data.objects["A"], bpy.data.objects["B"], ["B_hand.L", "B_hand.R"],
                    "a Rigify meta-rig", actor_hands=("A_hand.L", "A_hand.R"))

# The Human meta-rig left in its rest pose (arms out, as characters arrive), stood where the
# recorded B stood and facing A: B starts exactly as posed, eases into a natural standing
# pose of its own proportions (no arm still out to the side 0.6 s in), and its hand meets A's.
reset()
import addon_utils  # noqa: E402

bpy.ops.import_scene.reactgan(filepath=args.shake_glb)
recorded_b = bpy.data.objects["B"]
first = int(recorded_b.animation_data.action.frame_range[0])
bpy.context.scene.frame_set(first)
stood = {n: recorded_b.matrix_world @ recorded_b.pose.bones["B_" + n].head
         for n in ("neck", "head", "left_hip", "right_hip", "left_foot", "right_foot",
                   "left_shoulder", "right_shoulder")}
for obj in [recorded_b, *recorded_b.children]:
    bpy.data.objects.remove(obj, do_unlink=True)
facing = (stood["head"] - stood["neck"]).normalized().cross(
    stood["left_shoulder"] - stood["right_shoulder"]).normalized()
addon_utils.enable("rigify", default_set=True)
bpy.ops.object.armature_human_metarig_add()
rest_rig = bpy.context.active_object
ankle_height = rest_rig.data.bones["foot.L"].head_local.z
hips = (stood["left_hip"] + stood["right_hip"]) / 2
floor = min(stood["left_foot"].z, stood["right_foot"].z) - ankle_height
rest_rig.location = (hips.x, hips.y, floor)
rest_rig.rotation_euler = (0, 0, math.atan2(facing.x, -facing.y))
bpy.context.view_layer.update()
generate_on_reactor(bpy.data.objects["A"], rest_rig, ["hand.L", "hand.R"],
                    "the Human meta-rig in its rest pose")
side = (rest_rig.matrix_world @ rest_rig.pose.bones["upper_arm.L"].head -
        rest_rig.matrix_world @ rest_rig.pose.bones["upper_arm.R"].head).normalized()
bpy.context.scene.frame_set(first + 10)
sideways = []
for bone, sign in (("upper_arm.L", 1), ("upper_arm.R", -1)):
    pose_bone = rest_rig.pose.bones[bone]
    arm = (rest_rig.matrix_world @ pose_bone.tail - rest_rig.matrix_world @ pose_bone.head).normalized()
    sideways.append(math.degrees(arm.angle(side * sign)))
check(min(sideways) > 35, f"the rest-posed meta-rig's arms come down from the T-pose "
      f"(upper arms {sideways[0]:.0f} and {sideways[1]:.0f} degrees from pointing sideways)")

# The rig Rigify generates from the Human meta-rig, as the reactor: its DEF- bones follow
# constraints from the controls, so Generate bakes onto the FK controls (IK switched to FK).
# With the constraints live, its limbs' DEF- bones must point as the reaction reactgan
# retargets onto this rig (the CLI run here on the same actor, start and rig).
reset()
scene = bpy.context.scene
bpy.ops.import_scene.reactgan(filepath=args.shake_glb)
recorded_b = bpy.data.objects["B"]
for obj in [recorded_b, *recorded_b.children]:
    bpy.data.objects.remove(obj, do_unlink=True)
addon_utils.enable("rigify", default_set=True)
bpy.ops.object.armature_human_metarig_add()
control_meta = bpy.context.active_object
bpy.ops.pose.rigify_generate()
control_rig = next(o for o in bpy.data.objects if o.type == "ARMATURE" and o.data.get("rig_id"))
bpy.data.objects.remove(control_meta, do_unlink=True)
control_rig.location = (hips.x, hips.y, floor)  # where the recorded B stood, facing A
control_rig.rotation_euler = (0, 0, math.atan2(facing.x, -facing.y))
bpy.context.view_layer.update()
actor = bpy.data.objects["A"]
first, last = (int(x) for x in actor.animation_data.action.frame_range)
from io_reactgan import preferences as addon_preferences, reactor as addon_reactor, sampling as addon_sampling  # noqa: E402
reference_dir = os.path.join(args.work, "rigify_reference")
os.makedirs(reference_dir, exist_ok=True)
addon_sampling.write_sample(os.path.join(reference_dir, "actor.json"),
                            addon_sampling.sample_armature(scene, actor, first, last))
addon_sampling.write_sample(os.path.join(reference_dir, "start.json"),
                            addon_reactor.start_sample(scene, control_rig, first))
addon_reactor.export_rig(bpy.context, control_rig, os.path.join(reference_dir, "rig.fbx"))
reference_command = [args.binary, "react", "--input", os.path.join(reference_dir, "actor.json"),
                     "--start", os.path.join(reference_dir, "start.json"),
                     "--rig", os.path.join(reference_dir, "rig.fbx"),
                     "--out", os.path.join(reference_dir, "reaction.glb")]
if scene.reactgan_contacts:
    reference_command.append("--contacts")
reference_model = bpy.path.abspath(scene.reactgan_model or addon_preferences.get(bpy.context).default_model)
if reference_model:
    reference_command += ["--model", reference_model]
import subprocess  # noqa: E402

subprocess.run(reference_command, check=True, capture_output=True)
generate_on_reactor(actor, control_rig, ["DEF-hand.L", "DEF-hand.R"], "Rigify's generated control rig")
fk_keyed = control_rig.animation_data.action.fcurves.find('pose.bones["upper_arm_fk.L"].rotation_quaternion', index=0)
check(fk_keyed is not None, "the reaction is keyed on the FK controls (upper_arm_fk.L)")
check(abs(control_rig.pose.bones["upper_arm_parent.L"]["IK_FK"] - 1.0) < 1e-6, "the arms are switched to FK")
before = set(bpy.data.objects)
import numpy  # noqa: E402

if "bool" not in numpy.__dict__:  # Blender 3.4's glTF importer uses np.bool (NumPy 1.24)
    numpy.bool = bool
bpy.ops.import_scene.gltf(filepath=os.path.join(reference_dir, "reaction.glb"))
reference_rig = next(o for o in bpy.data.objects if o not in before and o.type == "ARMATURE" and
                     any(b.name == "B_DEF-upper_arm.L" for b in o.pose.bones))
limbs = [("DEF-upper_arm.%s", "DEF-forearm.%s"), ("DEF-forearm.%s", "DEF-hand.%s"),
         ("DEF-thigh.%s", "DEF-shin.%s"), ("DEF-shin.%s", "DEF-foot.%s")]
angles = {}
for frame in range(first, last + 1, max(1, (last - first) // 20)):
    scene.frame_set(frame)
    for side in ("L", "R"):
        for a, b in limbs:
            a, b = a % side, b % side
            ours = (control_rig.matrix_world @ control_rig.pose.bones[b].head -
                    control_rig.matrix_world @ control_rig.pose.bones[a].head)
            theirs = (reference_rig.matrix_world @ reference_rig.pose.bones["B_" + b].head -
                      reference_rig.matrix_world @ reference_rig.pose.bones["B_" + a].head)
            angles.setdefault(a, []).append(math.degrees(ours.angle(theirs, 0.0)))
means = {bone: sum(v) / len(v) for bone, v in angles.items()}
worst_bone = max(means, key=means.get)
mean_angle = sum(means.values()) / len(means)
check(mean_angle <= 5 and means[worst_bone] <= 10,
      f"the control rig's DEF- limbs follow the reaction with its constraints live (mean "
      f"{mean_angle:.2f} degrees, worst {worst_bone} {means[worst_bone]:.2f})")

# Show Mapping on a Rigify Human meta-rig made here: the panel's list says which bone
# plays each joint, found from the hierarchy (Rigify has no bone called head or neck).
reset()
import addon_utils  # noqa: E402

addon_utils.enable("rigify", default_set=True)
bpy.ops.object.armature_human_metarig_add()
metarig = bpy.context.active_object
result = bpy.ops.reactgan.show_mapping()
shown = json.loads(bpy.context.window_manager.reactgan_mapping or "{}")
check(result == {"FINISHED"} and shown.get("armature") == metarig.name,
      f"Show Mapping maps the Rigify meta-rig ({bpy.context.window_manager.reactgan_status})")
expected_map = {"head": "spine.006", "neck": "spine.004", "torso": "spine.002",
                "left_shoulder": "upper_arm.L", "left_elbow": "forearm.L", "left_hand": "hand.L",
                "right_hip": "thigh.R", "right_knee": "shin.R", "right_foot": "foot.R"}
got_map = {joint: shown.get("map", {}).get(joint) for joint in expected_map}
check(got_map == expected_map, f"the meta-rig's bones play the right joints ({got_map})")
check(set(shown.get("sources", {}).values()) == {"structure"},
      f"the panel says the structure decided every joint ({shown.get('sources')})")

# --- A binary FBX written by Blender is a rig reactgan retargets onto (through Assimp).
reset()
bpy.ops.import_scene.reactgan(filepath=args.glb)
for obj in bpy.data.objects:
    obj.select_set(obj.name == "A" or (obj.parent is not None and obj.parent.name == "A"))
fbx = os.path.join(args.work, "character.fbx")
bpy.ops.export_scene.fbx(filepath=fbx, use_selection=True, add_leaf_bones=False, bake_anim=False)
import subprocess  # noqa: E402

on_fbx = subprocess.run([args.binary, "export", "--input", args.bvh, "--out",
                         os.path.join(args.work, "on_fbx.bvh"), "--rig", fbx],
                        capture_output=True, text=True)
check(on_fbx.returncode == 0 and os.path.exists(os.path.join(args.work, "on_fbx_A.bvh")),
      f"reactgan retargets onto a binary FBX from Blender ({(on_fbx.stdout + on_fbx.stderr).strip()[-200:]})")

# --- Errors leave the scene as it was.
def objects_after(call):
    """Runs an operator expected to fail. From Python, an operator that reports an ERROR
    raises RuntimeError with the message; the user sees the same message in the UI."""
    before = sorted(o.name for o in bpy.data.objects)
    try:
        result = call()
    except RuntimeError as error:
        print("     reported:", str(error).strip())
        result = {"CANCELLED"}
    return result, before == sorted(o.name for o in bpy.data.objects)


reset()
bpy.ops.import_scene.reactgan(filepath=args.bvh)
bpy.context.scene.reactgan_actor = bpy.data.objects["A"]
prefs = bpy.context.preferences.addons["io_reactgan"].preferences
prefs.binary_path = os.path.join(args.work, "no-such-reactgan")
result, same = objects_after(lambda: bpy.ops.reactgan.generate())
status = bpy.context.window_manager.reactgan_status
check(result == {"CANCELLED"} and same and "not found" in status, f"a missing binary is reported ({status})")
prefs.binary_path = args.binary

bad = os.path.join(args.work, "bad.glb")
with open(bad, "wb") as f:
    f.write(b"glTF\x02\x00\x00\x00garbage")
result, same = objects_after(lambda: bpy.ops.import_scene.reactgan(filepath=bad))
check(result == {"CANCELLED"} and same, "a bad .glb is reported and imports nothing")

bpy.context.scene.reactgan_model = os.path.join(args.work, "no-such-model")
result, same = objects_after(lambda: bpy.ops.reactgan.generate())
status = bpy.context.window_manager.reactgan_status
check(result == {"CANCELLED"} and same and "no-such-model" in status, f"a failing reactgan is reported ({status})")
bpy.context.scene.reactgan_model = ""

# An armature whose bones say nothing about what they are.
armature_data = bpy.data.armatures.new("Gizmo")
gizmo = bpy.data.objects.new("Gizmo", armature_data)
bpy.context.scene.collection.objects.link(gizmo)
bpy.context.view_layer.objects.active = gizmo
bpy.ops.object.mode_set(mode="EDIT")
for i in range(3):
    bone = armature_data.edit_bones.new(f"bone{i}")
    bone.head, bone.tail = (0, 0, i), (0, 0, i + 1)
bpy.ops.object.mode_set(mode="OBJECT")
gizmo.animation_data_create()
gizmo.animation_data.action = bpy.data.actions.new("GizmoAction")
gizmo.animation_data.action.fcurves.new("location", index=0).keyframe_points.insert(1, 0.0)
gizmo.animation_data.action.fcurves[0].keyframe_points.insert(10, 1.0)
bpy.context.scene.reactgan_actor = gizmo
result, same = objects_after(lambda: bpy.ops.reactgan.generate())
status = bpy.context.window_manager.reactgan_status
check(result == {"CANCELLED"} and same and "cannot map" in status and "Gizmo" in status,
      f"a rig that cannot be mapped is reported, naming it ({status})")

# 6,000 unmappable bones with long names: reactgan's error once filled the output pipe and
# both processes waited forever; now it goes to a file and comes back short.
bpy.context.view_layer.objects.active = gizmo
bpy.ops.object.mode_set(mode="EDIT")
for i in range(6000):
    bone = armature_data.edit_bones.new(f"a_rather_long_unmappable_bone_name_{i:05d}")
    bone.head, bone.tail = (1, 0, i * 0.001), (1, 0, i * 0.001 + 0.001)
bpy.ops.object.mode_set(mode="OBJECT")
result, same = objects_after(lambda: bpy.ops.reactgan.generate())
status = bpy.context.window_manager.reactgan_status
check(result == {"CANCELLED"} and same and "cannot map" in status and len(status) < 2000,
      f"a 6,000-bone rig is reported in a short message ({len(status)} characters)")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
