"""Makes Blender's own rigs and exports each as .glb and .fbx, as a new Blender user would.

    blender -b --factory-startup --python scripts/make_rigify_rigs.py -- OUT_DIR

Writes OUT_DIR/{metarig,basic_human,rigify_deform}.{glb,fbx}: Rigify's Human meta-rig, its
Basic Human meta-rig, and the rig Rigify generates from the Human meta-rig, exported for an
engine with deform bones only. Used by the retarget tests (tests/blender/run_rigify_test.sh).
"""
import os
import sys

import addon_utils
import bpy


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    addon_utils.enable("rigify", default_set=True)


def export(name, out_dir, deform_only=False):
    bpy.ops.export_scene.gltf(filepath=os.path.join(out_dir, name + ".glb"), export_format="GLB",
                              use_selection=True, export_def_bones=deform_only,
                              export_animations=False)
    bpy.ops.export_scene.fbx(filepath=os.path.join(out_dir, name + ".fbx"), use_selection=True,
                             object_types={"ARMATURE"}, use_armature_deform_only=deform_only,
                             bake_anim=False)


def only_selected(obj):
    bpy.ops.object.mode_set(mode="OBJECT")
    bpy.ops.object.select_all(action="DESELECT")
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj


def main():
    out_dir = sys.argv[sys.argv.index("--") + 1]
    os.makedirs(out_dir, exist_ok=True)
    reset()
    bpy.ops.object.armature_human_metarig_add()
    only_selected(bpy.context.active_object)
    export("metarig", out_dir)
    reset()
    bpy.ops.object.armature_basic_human_metarig_add()
    only_selected(bpy.context.active_object)
    export("basic_human", out_dir)
    reset()
    bpy.ops.object.armature_human_metarig_add()
    metarig = bpy.context.active_object
    only_selected(metarig)
    bpy.ops.pose.rigify_generate()
    rig = next(o for o in bpy.data.objects if o.type == "ARMATURE" and o is not metarig)
    only_selected(rig)
    export("rigify_deform", out_dir, deform_only=True)
    print("rigs written to", out_dir)


main()
