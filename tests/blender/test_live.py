# Live in real Blender, headless: the add-on installed from its zip, reactgan's Python module
# found beside the binary. With Live on and the timeline set frame by frame, the reactor's bones
# follow the streaming reaction (computed here independently through the module), at 15 and at
# 30 fps; scrubbing back re-reacts from the start frame; Bake gives Generate's action within
# 1 mm; without a reactor a stickman follows, and goes with Live; a module that cannot load is
# reported and Generate still works.
# blender -b --factory-startup -noaudio --python test_live.py -- \
#   --zip io_reactgan.zip --binary reactgan --work DIR --shake_glb X.glb --module_dir BUILD/python
import argparse
import os
import sys
import time

import bpy
from mathutils import Vector

parser = argparse.ArgumentParser()
for name in ("zip", "binary", "work", "shake_glb", "module_dir"):
    parser.add_argument("--" + name, required=True)
args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:])

failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def reset(module_path=""):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.preferences.addon_enable(module="io_reactgan")
    prefs = bpy.context.preferences.addons["io_reactgan"].preferences
    prefs.binary_path = args.binary
    prefs.module_path = module_path
    bpy.ops.import_scene.reactgan(filepath=args.shake_glb)
    scene = bpy.context.scene
    scene.reactgan_actor = bpy.data.objects["A"]
    return scene


def frame_range(armature):
    first, last = armature.animation_data.action.frame_range
    return int(first), int(last)


def y_up(v):
    return Vector((v.x, v.z, -v.y))


def hands(armature, prefix="B_"):
    return [y_up(armature.matrix_world @ armature.pose.bones[prefix + n].head) for n in ("left_hand", "right_hand")]


bpy.ops.preferences.addon_install(filepath=args.zip, overwrite=True)
bpy.ops.preferences.addon_enable(module="io_reactgan")
from io_reactgan import live, reactor as reactor_rig, sampling  # noqa: E402  (installed just now)

# --- A module that cannot load: said clearly, Live stays off, Generate still works.
empty = os.path.join(args.work, "no-module-here")
os.makedirs(empty, exist_ok=True)
scene = reset(module_path=empty)
scene.reactgan_live = True
status = bpy.context.window_manager.reactgan_status
check(not scene.reactgan_live and not live.running(), "Live stays off without the module")
check(status.startswith("error: Live needs reactgan's Python module") and empty in status
      and "Generate still works" in status, f"the panel says why ({status[:160]})")
check(bpy.ops.reactgan.generate() == {"FINISHED"}, "Generate still works through the binary")

# --- The reference: the streaming reaction to the actor's motion, through the module.
sys.path.append(args.module_dir)
import reactgan  # noqa: E402

scene = reset()
actor, reactor = bpy.data.objects["A"], bpy.data.objects["B"]
first, last = frame_range(actor)
model = reactgan.Model(reactgan.shipped_model("sbu-streaming"))


def streaming_reference(start_pose):
    path = os.path.join(args.work, "reference.json")
    actor = bpy.data.objects["A"]
    sampling.write_sample(path, sampling.sample_armature(bpy.context.scene, actor, first, last))
    clip = reactgan.read_motion(path)
    stream = model.stream(start=start_pose, fps=clip.fps)  # at the scene's rate
    b = [frame for frame in map(stream.step, clip.a) if frame is not None]
    return b + list(stream.finish())


start_path = os.path.join(args.work, "start.json")
sampling.write_sample(start_path, reactor_rig.start_sample(scene, reactor, first))
reference = streaming_reference(reactgan.read_motion(start_path).a[0])
check(len(reference) == last - first + 1, f"the reference covers the clip ({len(reference)} frames)")

# --- Live on the reactor's own rig: it follows the streaming reaction frame by frame.
scene.reactgan_reactor = reactor
scene.reactgan_live = True
status = bpy.context.window_manager.reactgan_status
check(scene.reactgan_live and live.running(), f"Live turns on ({status})")
check(reactor.animation_data.action is None, "the reactor's own action is set aside while Live is on")


def follow(armature, reference, start_pose):
    """Sets the frames one by one; returns each frame's hands, how far they are from the
    reference B's (the IK's error) and from the IK fit of it onto the armature's rig (how
    exactly Live poses the bones), and the frame changes' times."""
    session = live._session
    followed, from_b, from_fit, seconds = {}, [], [], []
    for frame in range(first, last + 1):
        began = time.perf_counter()
        scene.frame_set(frame)
        seconds.append(time.perf_counter() - began)
        followed[frame] = hands(armature)
        expected = [Vector(reference[frame - first][j]) for j in (5, 8)]  # SBU's hands
        from_b.append(max((p - q).length for p, q in zip(followed[frame], expected)))
        fit = session.rig.fit(reference[frame - first][None], fps=session.fps, start=start_pose)
        names = list(fit.joint_names)  # the rig's (B_left_hand), or the humanoid's (left_hand)
        joints = [names.index(("B_" + n)[len(session.prefix):]) for n in ("left_hand", "right_hand")]
        from_fit.append(max((p - Vector(fit.positions[0, j])).length for p, j in zip(followed[frame], joints)))
    return followed, max(from_b), max(from_fit), seconds


start_pose = reactgan.read_motion(start_path).a[0]
followed, from_b, from_fit, seconds = follow(reactor, reference, start_pose)
travel = max((followed[f][1] - followed[first][1]).length for f in followed)
check(from_fit < 1e-3, f"the reactor's hands are where the IK of the streaming reaction puts them ({from_fit * 1000:.3f} mm)")
check(from_b < 0.05, f"which is the streaming reaction's, within the IK's error ({from_b * 100:.1f} cm)")
check(travel > 0.05, f"the reactor moves with it (its right hand travels {travel * 100:.0f} cm)")
print(f"Live frame change: median {sorted(seconds)[len(seconds) // 2] * 1000:.2f} ms "
      f"(reaction step, IK onto {len(reactor.data.bones)} bones, pose; Blender's own update included)")

# Scrubbing back re-reacts from the start frame, to the same pose as before.
back = first + 5
scene.frame_set(back)
drift = max((p - q).length for p, q in zip(hands(reactor), followed[back]))
check(drift < 1e-4, f"scrubbing back to frame {back} shows the same B ({drift * 1000:.3f} mm)")
check(live._session.pushed <= back - first + 1 + model.lookahead + 1,
      f"and re-reacted from the start frame ({live._session.pushed} frames of A streamed)")

# --- Bake equals Generate with Live's model.
scene.reactgan_model = reactgan.shipped_model("sbu-streaming")
check(bpy.ops.reactgan.bake_live() == {"FINISHED"}, f"Bake finishes ({bpy.context.window_manager.reactgan_status})")
check(not scene.reactgan_live and not live.running(), "Bake turns Live off")
baked = reactor.animation_data.action
check(baked is not None and baked.name.startswith("B_reaction"), f"Bake keys a new action ({baked.name if baked else None})")
check(bpy.ops.reactgan.generate() == {"FINISHED"}, "Generate with the same options finishes")
generated = reactor.animation_data.action


def bone_heads(action):
    reactor.animation_data.action = action
    heads = []
    for frame in range(first, last + 1):
        scene.frame_set(frame)
        heads.append([reactor.matrix_world @ bone.head for bone in reactor.pose.bones])
    return heads


difference = max((p - q).length for a, b in zip(bone_heads(baked), bone_heads(generated)) for p, q in zip(a, b))
check(generated != baked and difference < 0.001,
      f"Bake's action equals Generate's within 1 mm ({difference * 1000:.4f} mm, every bone, every frame)")

# --- A scene at 30 fps (the actor's keys played twice as fast): Live steps the reactor at the
# scene's rate, which resamples A to the model's and B back, so it shows what Bake (and
# Generate) give at that rate.
scene = reset()
scene.render.fps, scene.render.fps_base = 30, 1.0
actor, reactor = bpy.data.objects["A"], bpy.data.objects["B"]
reference = streaming_reference(start_pose)
sampling.write_sample(os.path.join(args.work, "a30.json"), sampling.sample_armature(scene, actor, first, last))
a_30 = reactgan.read_motion(os.path.join(args.work, "a30.json"))
offline = model.react(a_30.a, fps=a_30.fps, start=start_pose)
check(abs(a_30.fps - 30) < 1e-6 and len(reference) == last - first + 1,
      f"at 30 fps the reference covers the clip ({len(reference)} frames at {a_30.fps} fps)")
check(max(abs(p - q).max() for p, q in zip(reference, offline)) < 1e-4,
      "and streamed at 30 fps it is the offline reaction at 30 fps")
scene.reactgan_reactor = reactor
scene.reactgan_live = True
check(live.running() and abs(live._session.fps - 30) < 1e-6, f"Live turns on at 30 fps ({bpy.context.window_manager.reactgan_status})")
_followed, from_b, from_fit, _seconds = follow(reactor, reference, start_pose)
check(from_fit < 1e-3, f"at 30 fps the reactor's hands are where the IK of that reaction puts them ({from_fit * 1000:.3f} mm)")
check(from_b < 0.05, f"which is the 30 fps reaction's, within the IK's error ({from_b * 100:.1f} cm)")
scene.reactgan_live = False

# --- No reactor: a stickman follows (B placed by the model), and goes when Live does.
scene = reset()
scene.reactgan_model = ""
reference = streaming_reference(None)
scene.reactgan_live = True
stickman = bpy.data.objects.get("A_live")
check(stickman is not None and live.running(), f"without a reactor, Live shows a stickman ({bpy.context.window_manager.reactgan_status})")
if stickman is not None:
    _followed, from_b, from_fit, _seconds = follow(stickman, reference, live._session.body_pose)
    check(from_fit < 1e-3, f"the stickman's hands are where the IK puts them ({from_fit * 1000:.3f} mm)")
    check(from_b < 0.05, f"which is the streaming reaction's, within the IK's error ({from_b * 100:.1f} cm)")
scene.reactgan_live = False
check("A_live" not in bpy.data.objects and not live.running(), "Live off removes the stickman and its handler")
check(live._on_frame_change not in bpy.app.handlers.frame_change_post, "no handler is left behind")

# --- Reaction "Lively": Live steps the shipped lively streaming model, as closely.
scene = reset()
scene.reactgan_reaction = "LIVELY"
actor, reactor = bpy.data.objects["A"], bpy.data.objects["B"]
model = reactgan.Model(reactgan.shipped_model("sbu-streaming-lively"))
sampling.write_sample(start_path, reactor_rig.start_sample(scene, reactor, first))
start_pose = reactgan.read_motion(start_path).a[0]
lively_reference = streaming_reference(start_pose)
scene.reactgan_reactor = reactor
scene.reactgan_live = True
chosen = os.path.basename(live._session.model.path.rstrip("/")) if live.running() else None
check(chosen == "sbu-streaming-lively", f"with Reaction Lively, Live steps models/sbu-streaming-lively ({chosen})")
if chosen:
    _followed, from_b, from_fit, _seconds = follow(reactor, lively_reference, start_pose)
    check(from_fit < 1e-3, f"the reactor's hands are where the IK of the lively reaction puts them ({from_fit * 1000:.3f} mm)")
    check(from_b < 0.05, f"which is the lively streaming reaction's, within the IK's error ({from_b * 100:.1f} cm)")
scene.reactgan_live = False

print(f"{len(failures)} failures")
