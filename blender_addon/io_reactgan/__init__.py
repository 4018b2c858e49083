# reactgan for Blender: import reactive interactions (.glb, or a BVH pair) written by
# reactgan, and generate a reaction to a selected armature with the reactgan binary.
bl_info = {
    "name": "reactgan: reactive interactions",
    "author": "reactgan",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > Reactive interaction; 3D View > Sidebar > reactgan",
    "description": "Import reactgan's two-character animations and generate how B reacts to A",
    "category": "Import-Export",
}

if "bpy" in locals():  # Blender's "Reload Scripts": pick up edited submodules
    import importlib

    for module in (compat, importer, stickman, sampling, reactor, mapping, live, generate, preferences):  # noqa: F821
        importlib.reload(module)
else:
    from . import compat, importer, stickman, sampling, reactor, mapping, live, generate, preferences

import bpy  # noqa: E402

_classes = (
    preferences.ReactganPreferences,
    importer.REACTGAN_OT_import,
    generate.REACTGAN_OT_generate,
    live.REACTGAN_OT_bake_live,
    mapping.REACTGAN_OT_show_mapping,
    generate.REACTGAN_PT_generate,
)


def _menu_import(self, _context):
    self.layout.operator(importer.REACTGAN_OT_import.bl_idname, text="Reactive interaction (.glb, .bvh)")


def register():
    for cls in _classes:
        bpy.utils.register_class(cls)
    generate.register_properties()
    mapping.register_properties()
    bpy.types.TOPBAR_MT_file_import.append(_menu_import)


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(_menu_import)
    mapping.unregister_properties()
    generate.unregister_properties()
    for cls in reversed(_classes):
        bpy.utils.unregister_class(cls)
