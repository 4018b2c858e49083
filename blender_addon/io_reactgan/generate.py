# Generate: the 3D view's sidebar panel. Samples the acting armature, runs
# `reactgan react` as a subprocess (an argument list, never a shell string), and imports
# the reaction (B) as a new armature beside the actor. In Blender's UI it polls the
# process from a timer so the interface keeps responding; headless (blender -b), it waits.
import os
import subprocess
import tempfile

import bpy
from bpy.props import BoolProperty, PointerProperty, StringProperty

from . import importer, mapping, preferences, reactor as reactor_rig, sampling


def _is_armature(_self, obj):
    return obj.type == "ARMATURE"


def register_properties():
    bpy.types.Scene.reactgan_actor = PointerProperty(
        name="Actor", type=bpy.types.Object, poll=_is_armature,
        description="The armature whose motion B reacts to (any humanoid rig: Rigify, Mixamo, ...)")
    bpy.types.Scene.reactgan_reactor = PointerProperty(
        name="Reactor", type=bpy.types.Object, poll=_is_armature,
        description="Optional: the reacting character's armature. It starts from its pose at the "
                    "actor's first frame and gets the reaction as a new action on its own rig")
    bpy.types.Scene.reactgan_contacts = BoolProperty(
        name="Contacts", default=True,
        description="Hands that come close meet, feet stay on the floor (react --contacts)")
    bpy.types.Scene.reactgan_model = StringProperty(
        name="Model", subtype="DIR_PATH",
        description="Model folder (empty: the add-on preferences' default, else reactgan's own)")
    bpy.types.WindowManager.reactgan_status = StringProperty(name="Status")


def unregister_properties():
    del bpy.types.WindowManager.reactgan_status
    del bpy.types.Scene.reactgan_model
    del bpy.types.Scene.reactgan_contacts
    del bpy.types.Scene.reactgan_reactor
    del bpy.types.Scene.reactgan_actor


def _last_line(text):
    lines = [line for line in text.strip().splitlines() if line.strip()]
    return lines[-1] if lines else "no output"


class REACTGAN_OT_generate(bpy.types.Operator):
    """Generate B's reaction to the actor's motion with reactgan, as a new armature"""

    bl_idname = "reactgan.generate"
    bl_label = "Generate Reaction"
    bl_options = {"REGISTER", "UNDO"}

    _process = None
    _timer = None

    def fail(self, context, message):
        context.window_manager.reactgan_status = "error: " + message
        self.report({"ERROR"}, message)
        self._cleanup(context)
        return {"CANCELLED"}

    def _cleanup(self, context):
        if self._timer is not None:
            context.window_manager.event_timer_remove(self._timer)
            self._timer = None
        log = getattr(self, "_log", None)
        if log is not None and not log.closed:
            log.close()
        if getattr(self, "_workdir", None) is not None:
            self._workdir.cleanup()
            self._workdir = None
        if context.workspace:
            context.workspace.status_text_set(None)

    def _start(self, context):
        scene = context.scene
        actor = scene.reactgan_actor
        if actor is None or actor.type != "ARMATURE":
            raise importer.ReactganError("pick the acting armature first")
        binary = preferences.binary(context)
        if binary is None:
            configured = preferences.get(context).binary_path
            raise importer.ReactganError(
                f"reactgan binary not found ({configured or 'not on PATH'}): set its path in the add-on preferences")
        start, end = sampling.action_range(actor, scene)
        if end - start < 1:
            raise importer.ReactganError(f"{actor.name} has fewer than two frames to react to")
        self._workdir = tempfile.TemporaryDirectory(prefix="reactgan-")
        motion = os.path.join(self._workdir.name, "actor.json")
        self._output = os.path.join(self._workdir.name, "reaction.glb")
        sampling.write_sample(motion, sampling.sample_armature(scene, actor, start, end))
        command = [binary, "react", "--input", motion, "--out", self._output]
        if scene.reactgan_contacts:
            command.append("--contacts")
        reactor = scene.reactgan_reactor
        if reactor is not None:
            if reactor == actor:
                raise importer.ReactganError("the reactor must be another armature than the actor")
            # B starts as the reactor stands at the actor's first frame, on the reactor's rig.
            start_file = os.path.join(self._workdir.name, "start.json")
            rig_file = os.path.join(self._workdir.name, "reactor.fbx")
            sampling.write_sample(start_file, reactor_rig.start_sample(scene, reactor, start))
            reactor_rig.export_rig(context, reactor, rig_file)
            command += ["--start", start_file, "--rig", rig_file]
        self._reactor_name = reactor.name if reactor is not None else None
        self._end_frame = end
        model = bpy.path.abspath(scene.reactgan_model or preferences.get(context).default_model)
        if model:
            command += ["--model", model]
        self._motion = motion
        self._start_frame = start
        self._actor_name = actor.name
        # Output goes to a file, not a pipe: a pipe that nobody reads until the process ends
        # fills up (64 KB) and both sides wait forever.
        self._log = open(os.path.join(self._workdir.name, "reactgan.log"), "w+", encoding="utf-8")
        self._process = subprocess.Popen(command, stdout=self._log, stderr=subprocess.STDOUT, text=True)
        context.window_manager.reactgan_status = f"reacting to {end - start + 1} frames of {actor.name}..."

    def _read_log(self):
        self._process.wait()
        self._log.seek(0)
        output = self._log.read(1 << 20)  # bounded: reactgan's messages are short
        self._log.close()
        return output

    def _finish(self, context):
        output = self._read_log()
        if self._process.returncode != 0:
            # reactgan names its input file; here that file is the sampled armature.
            output = output.replace(self._motion, f"armature '{self._actor_name}'")
            return self.fail(context, "reactgan failed: " + _last_line(output))
        try:
            before = set(bpy.data.objects)
            armatures = importer.import_reaction(context, self._output)
        except importer.ReactganError as error:
            return self.fail(context, str(error))
        # The file holds A again (re-rigged) and B: keep B only, starting at the actor's frame.
        created = [o for o in bpy.data.objects if o not in before]
        reaction = next((a for a in armatures if a.name.startswith("B")), None)
        keep = {reaction} | {o for o in created if o.parent == reaction} if reaction else set()
        importer.remove_objects([o for o in created if o not in keep])
        if reaction is None:
            return self.fail(context, "reactgan's file has no character B")
        if self._reactor_name is not None:
            return self._finish_on_reactor(context, reaction, keep)
        reaction.name = self._actor_name + "_reaction"
        shift_action(reaction, self._start_frame)
        for child in reaction.children:
            child.name = reaction.name + "_stickman"
        importer.fit_scene_range(context.scene, [reaction, context.scene.reactgan_actor])
        message = f"{reaction.name}: reaction to {self._actor_name}"
        context.window_manager.reactgan_status = message
        self.report({"INFO"}, message)
        self._cleanup(context)
        return {"FINISHED"}

    def _finish_on_reactor(self, context, reaction, imported):
        scene = context.scene
        reactor = bpy.data.objects.get(self._reactor_name)
        shift_action(reaction, self._start_frame)
        try:
            action = reactor_rig.transfer_action(scene, reaction, reactor, self._start_frame,
                                                 self._end_frame)
        except importer.ReactganError as error:
            importer.remove_objects(list(imported))
            return self.fail(context, str(error))
        importer.remove_objects(list(imported))
        importer.fit_scene_range(scene, [reactor, scene.reactgan_actor])
        message = f"{reactor.name}: new action {action.name}, reacting to {self._actor_name}"
        context.window_manager.reactgan_status = message
        self.report({"INFO"}, message)
        self._cleanup(context)
        return {"FINISHED"}

    def execute(self, context):
        try:
            self._start(context)
        except (importer.ReactganError, OSError) as error:
            return self.fail(context, str(error))
        if bpy.app.background or context.window is None:
            return self._finish(context)  # nothing to keep responsive: wait
        self._timer = context.window_manager.event_timer_add(0.1, window=context.window)
        context.window_manager.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        if event.type == "ESC":
            self._process.kill()
            self._read_log()
            return self.fail(context, "cancelled")
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        if self._process.poll() is None:
            context.workspace.status_text_set("reactgan: " + context.window_manager.reactgan_status + " (Esc cancels)")
            return {"PASS_THROUGH"}
        return self._finish(context)


def shift_action(armature, frames):
    """Moves the armature's action so that its first key is at `frames`."""
    action = armature.animation_data.action if armature.animation_data else None
    if not action:
        return
    offset = frames - action.frame_range[0]
    for curve in action.fcurves:
        for key in curve.keyframe_points:
            key.co.x += offset
            key.handle_left.x += offset
            key.handle_right.x += offset


class REACTGAN_PT_generate(bpy.types.Panel):
    bl_label = "Reactive motion"
    bl_idname = "REACTGAN_PT_generate"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "reactgan"

    def draw(self, context):
        layout = self.layout
        layout.prop(context.scene, "reactgan_actor")
        layout.prop(context.scene, "reactgan_reactor")
        layout.prop(context.scene, "reactgan_contacts")
        layout.prop(context.scene, "reactgan_model")
        layout.operator(REACTGAN_OT_generate.bl_idname, icon="ARMATURE_DATA")
        layout.operator(mapping.REACTGAN_OT_show_mapping.bl_idname, icon="BONE_DATA")
        status = context.window_manager.reactgan_status
        if status:
            layout.label(text=status, icon="ERROR" if status.startswith("error") else "INFO")
        mapping.draw_mapping(layout, context)
