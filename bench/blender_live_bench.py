# The cost of one Blender frame change with Live on (the streaming step, the IK onto the
# reactor's rig and the pose update, Blender's own update included), on a Mixamo-like rig of
# 62 bones (fingers included) standing where the recorded B of a real handshake stood.
# Run by bench/live_bench.sh:
# blender -b --factory-startup -noaudio --python blender_live_bench.py -- ZIP BINARY SHAKE.glb
import statistics
import sys
import time

import bpy

zip_path, binary, glb = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True)
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_enable(module="io_reactgan")
bpy.context.preferences.addons["io_reactgan"].preferences.binary_path = binary
bpy.ops.import_scene.reactgan(filepath=glb)
scene = bpy.context.scene
recorded_b = bpy.data.objects["B"]
first, last = (int(f) for f in recorded_b.animation_data.action.frame_range)
scene.frame_set(first)
joint = {n: recorded_b.matrix_world @ recorded_b.pose.bones["B_" + n].head for n in
         ("pelvis", "torso", "neck", "head", "left_shoulder", "left_elbow", "left_hand", "right_shoulder",
          "right_elbow", "right_hand", "left_hip", "left_knee", "left_foot", "right_hip", "right_knee",
          "right_foot")}
for obj in [recorded_b, *recorded_b.children]:
    bpy.data.objects.remove(obj, do_unlink=True)
up = (joint["head"] - joint["neck"]).normalized()
forward = up.cross(joint["left_shoulder"] - joint["right_shoulder"]).normalized()
bones = [("Hips", joint["pelvis"], joint["torso"], None),
         ("Spine", joint["torso"], joint["torso"].lerp(joint["neck"], 0.33), "Hips"),
         ("Spine1", joint["torso"].lerp(joint["neck"], 0.33), joint["torso"].lerp(joint["neck"], 0.66), "Spine"),
         ("Spine2", joint["torso"].lerp(joint["neck"], 0.66), joint["neck"], "Spine1"),
         ("Neck", joint["neck"], joint["head"], "Spine2"),
         ("Head", joint["head"], joint["head"] + up * 0.12, "Neck"),
         ("HeadTop_End", joint["head"] + up * 0.12, joint["head"] + up * 0.2, "Head")]
for side, Side in (("left", "Left"), ("right", "Right")):
    hand = joint[side + "_hand"]
    along = (hand - joint[side + "_elbow"]).normalized()
    bones += [(Side + "Shoulder", joint["neck"].lerp(joint[side + "_shoulder"], 0.3), joint[side + "_shoulder"], "Spine2"),
              (Side + "Arm", joint[side + "_shoulder"], joint[side + "_elbow"], Side + "Shoulder"),
              (Side + "ForeArm", joint[side + "_elbow"], hand, Side + "Arm"),
              (Side + "Hand", hand, hand + along * 0.08, Side + "ForeArm"),
              (Side + "UpLeg", joint[side + "_hip"], joint[side + "_knee"], "Hips"),
              (Side + "Leg", joint[side + "_knee"], joint[side + "_foot"], Side + "UpLeg"),
              (Side + "Foot", joint[side + "_foot"], joint[side + "_foot"] + forward * 0.12, Side + "Leg"),
              (Side + "ToeBase", joint[side + "_foot"] + forward * 0.12, joint[side + "_foot"] + forward * 0.18, Side + "Foot")]
    for f, finger in enumerate(("Thumb", "Index", "Middle", "Ring", "Pinky")):
        base = hand + along * 0.08 + forward * (0.02 * (f - 2))
        parent = Side + "Hand"
        for k in range(1, 5):
            name = f"{Side}Hand{finger}{k}"
            bones.append((name, base + along * 0.025 * (k - 1), base + along * 0.025 * k, parent))
            parent = name
data = bpy.data.armatures.new("mixamo")
reactor = bpy.data.objects.new("Mixamo", data)
scene.collection.objects.link(reactor)
bpy.context.view_layer.objects.active = reactor
bpy.ops.object.mode_set(mode="EDIT")
for name, head, tail, parent in bones:
    bone = data.edit_bones.new("mixamorig:" + name)
    bone.head, bone.tail = head, tail
    if parent:
        bone.parent = data.edit_bones["mixamorig:" + parent]
bpy.ops.object.mode_set(mode="OBJECT")
scene.reactgan_actor = bpy.data.objects["A"]
scene.reactgan_reactor = reactor
scene.reactgan_live = True
assert scene.reactgan_live, bpy.context.window_manager.reactgan_status
seconds = []
for lap in range(20):  # playing: one frame after another, then back to the start
    for frame in range(first, last + 1):
        began = time.perf_counter()
        scene.frame_set(frame)
        seconds.append(time.perf_counter() - began)
print(f"blender Live frame change ({len(data.bones)} bones, Mixamo-like): "
      f"median {statistics.median(seconds) * 1e3:.2f} ms, 95th percentile "
      f"{sorted(seconds)[int(0.95 * len(seconds))] * 1e3:.2f} ms over {len(seconds)} frame changes")
