# Generate: the 3D view's sidebar panel. Samples the acting armature, runs
# `reactgan react` as a subprocess (an argument list, never a shell string), and imports
# the reaction (B) as a new armature beside the actor. In Blender's UI it polls the
# process from a timer so the interface keeps responding; headless (blender -b), it waits.
import os
import subprocess
import tempfile

import bpy
from bpy.props import BoolProperty, EnumProperty, IntProperty, PointerProperty, StringProperty

from . import importer, live, mapping, preferences, reactor as reactor_rig, sampling


def _is_armature(_self, obj):
    return obj.type == "ARMATURE"


# The shipped models Generate offers by name (react --model NAME); numbers from
# crossval --split loso on SBU's held-out people (docs/evaluation.md).
REACTIONS = [
    ("CLOSE", "Close", "B as near the recorded person as reactgan gets (the least error; moves "
     "about 0.7 as far and half as fast as a person): models/sbu"),
    ("LIVELY", "Lively", "B moves further and faster, nearer a person, and on time (on held-out "
     "people 0.81-0.83 of the movement, 0.65-0.67 of the peak speed) at a somewhat larger "
     "error: models/sbu-lively"),
]
SHIPPED_MODEL = {"CLOSE": None, "LIVELY": "sbu-lively"}


def chosen_model(context):
    """--model for react: the scene's Model folder, else the preferences' default, else the
    shipped sampler for Variations, else the Reaction's shipped model by name (None: react's
    own default)."""
    scene = context.scene
    folder = scene.reactgan_model or preferences.get(context).default_model
    if folder:
        return bpy.path.abspath(folder)
    if scene.reactgan_variations > 1:
        return "sbu-sampler"
    return SHIPPED_MODEL[scene.reactgan_reaction]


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
    bpy.types.Scene.reactgan_every_action = BoolProperty(
        name="Every action", default=False,
        description="React to each of the actor's actions (its current one, those in its NLA "
                    "tracks and those kept with a fake user) in one reactgan call: each reaction "
                    "gets its own armature, or its own action on the reactor")
    bpy.types.Scene.reactgan_variations = IntProperty(
        name="Variations", default=1, min=1, max=20,
        description="Different reactions to make (react --samples), each its own armature or "
                    "action named ..._reaction_1, _2, ...; from a model trained with --noise "
                    "(with no Model folder, the shipped models/sbu-sampler)")
    bpy.types.Scene.reactgan_seed = IntProperty(
        name="Seed", default=1, min=0,
        description="Which variations: the same seed gives the same ones (react --seed)")
    bpy.types.Scene.reactgan_reaction = EnumProperty(
        name="Reaction", items=REACTIONS, default="CLOSE",
        description="Which shipped model reacts when no Model folder is set")
    bpy.types.Scene.reactgan_model = StringProperty(
        name="Model", subtype="DIR_PATH",
        description="Model folder (empty: the add-on preferences' default, else the Reaction's "
                    "shipped model)")
    bpy.types.Scene.reactgan_live = BoolProperty(
        name="Live", default=False, update=lambda scene, context: live.on_toggle(scene, context),
        description="The reactor follows the actor as the timeline plays or is scrubbed, in Blender "
                    "(reactgan's Python module and a streaming model: the scene's Model when it "
                    "streams, else the Reaction's, models/sbu-streaming or "
                    "models/sbu-streaming-lively). Bake keeps what it shows as an action")
    bpy.types.WindowManager.reactgan_status = StringProperty(name="Status")


def unregister_properties():
    live.stop(bpy.context)
    del bpy.types.WindowManager.reactgan_status
    del bpy.types.Scene.reactgan_live
    del bpy.types.Scene.reactgan_model
    del bpy.types.Scene.reactgan_reaction
    del bpy.types.Scene.reactgan_seed
    del bpy.types.Scene.reactgan_variations
    del bpy.types.Scene.reactgan_every_action
    del bpy.types.Scene.reactgan_contacts
    del bpy.types.Scene.reactgan_reactor
    del bpy.types.Scene.reactgan_actor


def _last_line(text):
    lines = [line for line in text.strip().splitlines() if line.strip()]
    return lines[-1] if lines else "no output"


def actor_actions(actor):
    """The actor's actions (its current one first, then by name): those that animate its
    bones and are its own, its current one, one in its NLA tracks, or one kept with a fake
    user (Blender's way to keep a library of actions), and not another object's action."""
    bones = {bone.name for bone in actor.data.bones}
    data = actor.animation_data
    current = data.action if data else None
    in_tracks = {strip.action for track in data.nla_tracks for strip in track.strips} if data else set()
    others = {o.animation_data.action for o in bpy.data.objects
              if o != actor and o.animation_data and o.animation_data.action}

    def animates_bones(action):
        return any(c.data_path.startswith('pose.bones["') and c.data_path.split('"')[1] in bones
                   for c in action.fcurves)

    found = [current] if current else []
    for action in sorted(bpy.data.actions, key=lambda a: a.name):
        if action in found or action in others or not animates_bones(action):
            continue
        if action in in_tracks or action.use_fake_user:
            found.append(action)
    return found


class Job:
    """One reaction to make: the actor's frames start..end (under `action`, None for the
    current motion), sampled into `motion`, reacted to into `output`; `sample` is its
    variation (1..K, 0 without variations)."""

    def __init__(self, action, start, end, motion, output, sample=0):
        self.action, self.start, self.end = action, start, end
        self.motion, self.output, self.sample = motion, output, sample

    def label(self, actor_name):
        return self.action if self.action else actor_name

    def suffix(self):
        return f"_{self.sample}" if self.sample else ""


def sample_path(path, sample):
    """reaction.glb -> reaction_3.glb: where react --samples writes sample 3."""
    stem, ext = os.path.splitext(path)
    return f"{stem}_{sample}{ext}"


def with_variations(jobs, variations):
    """Each job once per variation, reading the file react --samples writes for it."""
    if variations <= 1:
        return jobs
    return [Job(job.action, job.start, job.end, job.motion, sample_path(job.output, k), k)
            for job in jobs for k in range(1, variations + 1)]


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
        self._workdir = tempfile.TemporaryDirectory(prefix="reactgan-")
        self._jobs = self._sample_jobs(scene, actor)
        start = self._jobs[0].start
        if len(self._jobs) == 1:
            command = [binary, "react", "--input", self._jobs[0].motion, "--out", self._jobs[0].output]
        else:  # batch react: one process, one model load, every core
            command = [binary, "react", "--input", os.path.join(self._workdir.name, "in"),
                       "--out", os.path.join(self._workdir.name, "out"), "--formats", "glb"]
        if scene.reactgan_contacts:
            command.append("--contacts")
        if scene.reactgan_variations > 1:
            command += ["--samples", str(scene.reactgan_variations), "--seed", str(scene.reactgan_seed)]
            self._jobs = with_variations(self._jobs, scene.reactgan_variations)
        reactor = scene.reactgan_reactor
        if reactor is not None:
            if reactor == actor:
                raise importer.ReactganError("the reactor must be another armature than the actor")
            # B starts as the reactor stands at the actor's first frame, on the reactor's rig
            # (with Every action: the first action's first frame, for all of them).
            start_file = os.path.join(self._workdir.name, "start.json")
            rig_file = os.path.join(self._workdir.name, "reactor.fbx")
            sampling.write_sample(start_file, reactor_rig.start_sample(scene, reactor, start))
            reactor_rig.export_rig(context, reactor, rig_file)
            command += ["--start", start_file, "--rig", rig_file]
        self._reactor_name = reactor.name if reactor is not None else None
        model = chosen_model(context)
        if model:
            command += ["--model", model]
        self._actor_name = actor.name
        # Output goes to a file, not a pipe: a pipe that nobody reads until the process ends
        # fills up (64 KB) and both sides wait forever.
        self._log = open(os.path.join(self._workdir.name, "reactgan.log"), "w+", encoding="utf-8")
        self._process = subprocess.Popen(command, stdout=self._log, stderr=subprocess.STDOUT, text=True)
        motions = {job.motion: job.end - job.start + 1 for job in self._jobs}
        frames = sum(motions.values())
        what = f"{len(motions)} actions" if len(motions) > 1 else actor.name
        if scene.reactgan_variations > 1:
            what += f", {scene.reactgan_variations} variations each"
        context.window_manager.reactgan_status = f"reacting to {frames} frames of {what}..."

    def _sample_jobs(self, scene, actor):
        """The actor sampled into named-joint JSON: its current motion, or with Every action
        each action that animates it (IN/000.json ... for one batch call)."""
        work = self._workdir.name
        if not scene.reactgan_every_action:
            start, end = sampling.action_range(actor, scene)
            if end - start < 1:
                raise importer.ReactganError(f"{actor.name} has fewer than two frames to react to")
            job = Job(None, start, end, os.path.join(work, "actor.json"), os.path.join(work, "reaction.glb"))
            sampling.write_sample(job.motion, sampling.sample_armature(scene, actor, start, end))
            return [job]
        actions = actor_actions(actor)
        if not actions:
            raise importer.ReactganError(f"{actor.name} has no actions to react to")
        os.makedirs(os.path.join(work, "in"))
        if actor.animation_data is None:
            actor.animation_data_create()
        current = actor.animation_data.action
        jobs = []
        try:
            for i, action in enumerate(actions):
                actor.animation_data.action = action
                start, end = sampling.action_range(actor, scene)
                if end - start < 1:
                    continue  # a pose, not a motion
                # Numbered files: action names may hold any character.
                job = Job(action.name, start, end, os.path.join(work, "in", f"{i:03d}.json"),
                          os.path.join(work, "out", f"{i:03d}.glb"))
                sampling.write_sample(job.motion, sampling.sample_armature(scene, actor, start, end))
                jobs.append(job)
        finally:
            actor.animation_data.action = current
        if not jobs:
            raise importer.ReactganError(f"none of {actor.name}'s actions has two frames to react to")
        return jobs

    def _read_log(self):
        self._process.wait()
        self._log.seek(0)
        output = self._log.read(1 << 20)  # bounded: reactgan's messages are short
        self._log.close()
        return output

    def _finish(self, context):
        output = self._read_log()
        for job in self._jobs:  # reactgan names its input files; here they are the actor's
            output = output.replace(job.motion, f"armature '{self._actor_name}'"
                                    + (f" (action {job.action})" if job.action else ""))
        done = [job for job in self._jobs if os.path.exists(job.output)]
        if self._process.returncode != 0 and not done:
            return self.fail(context, "reactgan failed: " + _last_line(output))
        messages = []
        try:
            with live.paused():
                for job in done:
                    messages.append(self._import_reaction(context, job))
        except importer.ReactganError as error:
            return self.fail(context, str(error))
        scene = context.scene
        target = bpy.data.objects.get(self._reactor_name) if self._reactor_name else None
        importer.fit_scene_range(scene, [target or bpy.data.objects.get(self._reaction_names[-1]),
                                         scene.reactgan_actor])
        failed = len(self._jobs) - len(done)
        message = "; ".join(messages) if len(messages) == 1 else f"{len(messages)} reactions: " + ", ".join(messages)
        if failed:
            message += f"; {failed} failed: " + _last_line(output)
        context.window_manager.reactgan_status = ("error: " if failed else "") + message
        self.report({"WARNING" if failed else "INFO"}, message)
        self._cleanup(context)
        return {"FINISHED"}

    def _import_reaction(self, context, job):
        message, name = import_job(context, job, self._actor_name, self._reactor_name)
        previous = getattr(self, "_reaction_names", []) if self._reactor_name is None else []
        self._reaction_names = previous + [name]
        return message

    def execute(self, context):
        try:
            with live.paused():  # sampling moves the timeline: Live must not follow it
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



def import_job(context, job, actor_name, reactor_name):
    """Imports one reaction: B alone, starting at the job's first frame, as an armature
    named after the actor (and action), or baked onto the reactor as a new action.
    Returns a message and the name of the armature that carries the reaction."""
    before = set(bpy.data.objects)
    # B only (the file holds A again, re-rigged), starting at the actor's frame.
    reaction, keep = importer.keep_character_b(before, importer.import_reaction(context, job.output))
    if reaction is None:
        raise importer.ReactganError("reactgan's file has no character B")
    shift_action(reaction, job.start)
    label = job.label(actor_name)
    if reactor_name is None:
        reaction.name = ((f"{actor_name}_{job.action}" if job.action else actor_name)
                         + "_reaction" + job.suffix())
        for child in reaction.children:
            child.name = reaction.name + "_stickman"
        return f"{reaction.name}: reaction to {label}", reaction.name
    reactor = bpy.data.objects.get(reactor_name)
    try:
        action = reactor_rig.transfer_action(context.scene, reaction, reactor, job.start, job.end)
    finally:
        importer.remove_objects(list(keep))
    if job.action or job.sample:
        action.name = (f"{reactor.name}_{job.action}" if job.action else reactor.name) + "_reaction" + job.suffix()
    return f"{reactor.name}: new action {action.name}, reacting to {label}", reactor.name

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
        layout.prop(context.scene, "reactgan_every_action")
        row = layout.row(align=True)
        row.prop(context.scene, "reactgan_variations")
        sub = row.row(align=True)
        sub.enabled = context.scene.reactgan_variations > 1
        sub.prop(context.scene, "reactgan_seed")
        row = layout.row()
        row.enabled = not (context.scene.reactgan_model or preferences.get(context).default_model
                           or context.scene.reactgan_variations > 1)
        row.label(text="Reaction:")
        row.prop(context.scene, "reactgan_reaction", expand=True)
        layout.prop(context.scene, "reactgan_model")
        layout.operator(REACTGAN_OT_generate.bl_idname, icon="ARMATURE_DATA")
        row = layout.row(align=True)
        row.prop(context.scene, "reactgan_live", toggle=True, icon="PLAY")
        row.operator(live.REACTGAN_OT_bake_live.bl_idname, icon="REC")
        layout.operator(mapping.REACTGAN_OT_show_mapping.bl_idname, icon="BONE_DATA")
        status = context.window_manager.reactgan_status
        if status:
            layout.label(text=status, icon="ERROR" if status.startswith("error") else "INFO")
        mapping.draw_mapping(layout, context)
