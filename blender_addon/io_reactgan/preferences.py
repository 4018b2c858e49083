# Add-on preferences: where the reactgan binary and its Python module are, and the model
# Generate uses by default.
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

    module_path: StringProperty(
        name="Python module folder",
        description="The folder holding reactgan's Python module, for Live (empty: found beside "
                    "the binary: BUILD/python in a build, PREFIX/lib/python3/dist-packages installed)",
        subtype="DIR_PATH",
    )

    def draw(self, _context):
        self.layout.prop(self, "binary_path")
        self.layout.prop(self, "default_model")
        self.layout.prop(self, "module_path")


def get(context):
    return context.preferences.addons[__package__].preferences


def binary(context):
    """The reactgan binary to run, or None when there is none."""
    configured = bpy.path.abspath(get(context).binary_path)
    if configured:
        return configured if os.path.isfile(configured) and os.access(configured, os.X_OK) else None
    return shutil.which("reactgan")


def module_folders(context):
    """Where reactgan's Python module may be: the configured folder alone, else beside the
    binary (a build's BUILD/bin/reactgan has BUILD/python; an install's PREFIX/bin has
    PREFIX/lib/python3/dist-packages)."""
    configured = bpy.path.abspath(get(context).module_path)
    if configured:
        return [configured]
    program = binary(context)
    if program is None:
        return []
    bin_dir = os.path.dirname(os.path.realpath(program))
    return [os.path.normpath(os.path.join(bin_dir, "..", "python")),
            os.path.normpath(os.path.join(bin_dir, "..", "lib", "python3", "dist-packages"))]
