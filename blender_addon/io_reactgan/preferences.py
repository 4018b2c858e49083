# Add-on preferences: where the reactgan binary is, and the model Generate uses by default.
import os
import shutil

import bpy
from bpy.props import StringProperty


class ReactganPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    binary_path: StringProperty(
        name="reactgan binary",
        description="The reactgan program (empty: the one on PATH)",
        subtype="FILE_PATH",
    )
    default_model: StringProperty(
        name="Default model",
        description="Model folder for Generate (empty: the model shipped with reactgan)",
        subtype="DIR_PATH",
    )

    def draw(self, _context):
        self.layout.prop(self, "binary_path")
        self.layout.prop(self, "default_model")


def get(context):
    return context.preferences.addons[__package__].preferences


def binary(context):
    """The reactgan binary to run, or None when there is none."""
    configured = bpy.path.abspath(get(context).binary_path)
    if configured:
        return configured if os.path.isfile(configured) and os.access(configured, os.X_OK) else None
    return shutil.which("reactgan")
