"""Checks that a game rig's IK bones drive its legs where reactgan's fit puts them.

    blender -b ik_feet.blend --python check_ik_targets.py -- RETARGETED.glb

RETARGETED.glb is `reactgan export --rig ik_feet.fbx`'s output. For character B, every bone
the file animates (the pelvis, the IK feet and the knee poles hung from the root) is posed
in the .blend's rig, whose shins carry IK constraints onto those feet and poles: with IK on,
each shin must end where the fitted ankle is and each knee must be where the fitted knee is.
Prints "ok ..." or "FAIL ..." per leg, then "N failures".
"""
import sys

import bpy
import numpy

if "bool" not in numpy.__dict__:  # Blender 3.4's glTF importer uses np.bool (NumPy 1.24)
    numpy.bool = bool

DRIVERS = ["pelvis", "foot.L", "foot.R", "knee_pole.L", "knee_pole.R"]


def main():
    path = sys.argv[sys.argv.index("--") + 1]
    rig = next(o for o in bpy.data.objects if o.type == "ARMATURE")
    before = set(bpy.data.objects)
    bpy.ops.import_scene.gltf(filepath=path)
    imported = [o for o in bpy.data.objects if o not in before and o.type == "ARMATURE"]
    fitted = next(o for o in imported if any(b.name.startswith("B_") for b in o.pose.bones))
    action = fitted.animation_data.action
    first, last = (int(round(x)) for x in action.frame_range)
    errors = {}
    for frame in range(first, last + 1, max(1, (last - first) // 30)):
        bpy.context.scene.frame_set(frame)
        for name in DRIVERS:  # parents first: the pelvis, then the loose IK bones
            source = fitted.pose.bones["B_" + name]
            delta = (fitted.matrix_world @ source.matrix) @ \
                (fitted.matrix_world @ source.bone.matrix_local).inverted()
            target = rig.pose.bones[name]
            target.matrix = rig.matrix_world.inverted() @ delta @ rig.matrix_world @ \
                target.bone.matrix_local
            bpy.context.view_layer.update()
        for side in ("L", "R"):
            shin = rig.pose.bones["shin." + side]
            ankle = fitted.matrix_world @ fitted.pose.bones["B_shin.%s_end" % side].head
            knee = fitted.matrix_world @ fitted.pose.bones["B_shin." + side].head
            errors.setdefault(side, []).append(((rig.matrix_world @ shin.tail - ankle).length,
                                                (rig.matrix_world @ shin.head - knee).length))
    failures = 0
    for side, pairs in sorted(errors.items()):
        ankle = max(a for a, _ in pairs)
        knee = max(k for _, k in pairs)
        verdict = ankle < 0.02 and knee < 0.03
        failures += not verdict
        print("%s leg %s: with IK on, the ankle is at most %.1f cm and the knee %.1f cm from "
              "the fit" % ("ok" if verdict else "FAIL", side, 100 * ankle, 100 * knee))
    print("%d failures" % failures)


main()
