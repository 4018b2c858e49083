# Live: while it is on, the reactor (its own rig, or a stickman) follows the actor as the
# timeline plays or is scrubbed, computed in Blender's own process by reactgan's Python
# module: the streaming model frame by frame as the timeline plays (B re-reacts from the
# start frame after a jump back), and the IK onto the reactor's rig in C++. Bake turns the
# reaction into an action, made as Generate makes it. When the module cannot load (Blender on
# another Python than reactgan was built for), Live says so and Generate still works through
# the reactgan binary.
import contextlib
import os
import sys
import tempfile

import bpy
from mathutils import Matrix, Quaternion, Vector

from . import importer, preferences, reactor as reactor_rig, sampling

# Blender is Z-up, reactgan Y-up (sampling.to_y_up): v_reactgan = TO_Y_UP @ v_blender.
TO_Y_UP = Matrix(((1, 0, 0), (0, 0, 1), (0, -1, 0)))
FROM_Y_UP = TO_Y_UP.transposed()

_session = None  # the Live session, one per Blender
_paused = 0  # > 0 while reactgan's own operators move the timeline


@contextlib.contextmanager
def paused():
    """Live ignores frame changes inside: Generate and Bake sample and key frame by frame."""
    global _paused
    _paused += 1
    try:
        yield
    finally:
        _paused -= 1


def load_module(context):
    """reactgan's Python module, or ReactganError saying why it cannot load."""
    for folder in preferences.module_folders(context):
        if os.path.isdir(folder) and folder not in sys.path:
            sys.path.append(folder)
    try:
        import reactgan
    except ImportError as error:
        where = ", ".join(preferences.module_folders(context)) or "no folder (no reactgan binary found)"
        raise importer.ReactganError(
            f"Live needs reactgan's Python module, which does not load in Blender's Python "
            f"{sys.version.split()[0]} (looked in {where}: {error}); set its folder in the add-on "
            "preferences. Generate still works through the reactgan binary") from error
    return reactgan


# The shipped streaming model of each Reaction (generate.REACTIONS).
STREAMING_MODEL = {"CLOSE": "sbu-streaming", "LIVELY": "sbu-streaming-lively"}


def live_model(context, module):
    """The scene's model when it streams, else the shipped streaming model of the scene's
    Reaction."""
    chosen = bpy.path.abspath(context.scene.reactgan_model or preferences.get(context).default_model)
    if chosen:
        model = module.Model(chosen.rstrip("/\\") or chosen)
        if model.can_stream:
            return model
    return module.Model(module.shipped_model(STREAMING_MODEL[context.scene.reactgan_reaction]))


def read_sample(module, path, sample):
    """A sampled armature as reactgan's 15 joints: (frames, 15, 3) and the frame rate."""
    sampling.write_sample(path, sample)
    clip = module.read_motion(path)
    return clip.a, clip.fps


class Session:
    """One Live run: A sampled once, the streaming reactor, the reactor's rig."""

    def __init__(self, context):
        scene = context.scene
        actor = scene.reactgan_actor
        if actor is None or actor.type != "ARMATURE":
            raise importer.ReactganError("pick the acting armature first")
        self.module = load_module(context)
        self.model = live_model(context, self.module)
        self.work = tempfile.TemporaryDirectory(prefix="reactgan-live-")
        self.start, self.end = sampling.action_range(actor, scene)
        if self.end - self.start < 1:
            raise importer.ReactganError(f"{actor.name} has fewer than two frames to react to")
        with paused():
            self.a, self.fps = read_sample(self.module, os.path.join(self.work.name, "actor.json"),
                                           sampling.sample_armature(scene, actor, self.start, self.end))
        reactor = scene.reactgan_reactor
        if reactor is not None and reactor == actor:
            raise importer.ReactganError("the reactor must be another armature than the actor")
        self.stashed_action, self.created, self.pose_before = None, [], {}
        self.b, self.pushed, self.last_frame = [], 0, None
        if reactor is not None:
            self._use_reactor(context, reactor)
        else:
            self._make_stickman(context, actor)

    def _use_reactor(self, context, reactor):
        """The reactor's rig (sent to reactgan as FBX, as Generate does) and its pose at the
        actor's first frame as B's start."""
        with paused():
            self.start_pose = read_sample(self.module, os.path.join(self.work.name, "start.json"),
                                          reactor_rig.start_sample(context.scene, reactor, self.start))[0][0]
            rig_file = os.path.join(self.work.name, "reactor.fbx")
            reactor_rig.export_rig(context, reactor, rig_file)
        self.stream = self.model.stream(start=self.start_pose, fps=self.fps)
        self.body_pose = self.start_pose  # the rig's proportions: B's first frame, as Generate's
        self.rig = self.module.Rig(rig_file)
        self.target_name, self.prefix = reactor.name, ""
        self.pose_before = {bone.name: bone.matrix_basis.copy() for bone in reactor.pose.bones}
        if reactor.animation_data and reactor.animation_data.action:
            # Its own action would pose it back on every frame: set aside while Live is on.
            self.stashed_action = reactor.animation_data.action
            self.stashed_action.use_fake_user = True
            reactor.animation_data.action = None

    def _make_stickman(self, context, actor):
        """No reactor: B as reactgan's humanoid with a stickman, placed by the model (as
        Generate places it), its body that of B's first frame (as Generate's rig takes it)."""
        self.start_pose = None
        self.stream = self.model.stream(fps=self.fps)
        self.body_pose = self.reaction_at(self.start)
        path = os.path.join(self.work.name, "stickman.glb")
        self.module.write(path, self.a[:1], self.body_pose[None], fps=self.fps)
        before = set(bpy.data.objects)
        scene_fps, fps_base = context.scene.render.fps, context.scene.render.fps_base
        armatures = importer.import_gltf(context, path)
        context.scene.render.fps, context.scene.render.fps_base = scene_fps, fps_base
        reaction, keep = importer.keep_character_b(before, armatures)
        if reaction.animation_data:
            reaction.animation_data.action = None
        reaction.name = actor.name + "_live"
        for child in reaction.children:
            child.name = reaction.name + "_stickman"
        self.created = list(keep)  # a preview: removed when Live goes off
        self.rig = self.module.Rig()
        self.target_name, self.prefix = reaction.name, "B_"

    def target(self):
        return bpy.data.objects.get(self.target_name)

    def reaction_at(self, frame):
        """B's joints (15, 3) at a Blender frame: the streaming reaction at the scene's rate,
        the reactor resampling A to the model's rate and B back as Generate does; a jump back
        re-reacts from the start frame."""
        if self.last_frame is not None and frame < self.last_frame:
            self.stream.reset()
            self.b, self.pushed = [], 0
        self.last_frame = frame
        index = min(max(frame, self.start), self.end) - self.start
        while len(self.b) <= index:
            if self.pushed < len(self.a):
                b = self.stream.step(self.a[self.pushed])
                self.pushed += 1
                if b is not None:
                    self.b.append(b)
            else:
                self.b.extend(self.stream.finish())
        return self.b[index]

    def show(self, frame):
        """Poses the reactor as B stands at frame."""
        armature = self.target()
        if armature is None:
            return
        fit = self.rig.fit(self.reaction_at(frame)[None], fps=self.fps, start=self.body_pose)
        pose_armature(armature, fit, self.prefix)

    def close(self):
        armature = self.target()
        if armature is not None:  # as it stood before Live
            for name, basis in self.pose_before.items():
                if name in armature.pose.bones:
                    armature.pose.bones[name].matrix_basis = basis
            if self.stashed_action is not None:
                armature.animation_data.action = self.stashed_action
        importer.remove_objects(self.created)
        self.work.cleanup()


def pose_armature(armature, fit, prefix=""):
    """Poses armature's bones from a RigFit's first frame: each bone named as a rig joint
    (after prefix) goes to the joint's position, turned from its rest as the joint turns
    from its own; the others follow their parent at rest (as Generate's transfer does)."""
    index = {name: j for j, name in enumerate(fit.joint_names)}
    to_armature = armature.matrix_world.inverted()
    targets = {}
    for bone in reactor_rig.bones_parents_first(armature):
        name = bone.name[len(prefix):] if prefix and bone.name.startswith(prefix) else bone.name
        j = index.get(name)
        if j is not None:
            turn = Quaternion(fit.rotations[0, j]) @ Quaternion(fit.rest_rotations[j]).inverted()
            turn_here = FROM_Y_UP @ turn.to_matrix() @ TO_Y_UP
            own_rest = (armature.matrix_world @ bone.matrix_local).to_3x3().normalized()
            world = Matrix.Translation(FROM_Y_UP @ Vector(fit.positions[0, j])) @ (turn_here @ own_rest).to_4x4()
            targets[bone.name] = to_armature @ world
        elif bone.parent is not None:
            targets[bone.name] = targets[bone.parent.name] @ bone.parent.matrix_local.inverted() @ bone.matrix_local
        else:
            targets[bone.name] = bone.matrix_local.copy()
    for bone in armature.data.bones:
        pose_bone = armature.pose.bones[bone.name]
        pose_bone.rotation_mode = "QUATERNION"
        pose_bone.matrix_basis = reactor_rig.basis(bone, targets)


def _on_frame_change(scene, _depsgraph=None):
    if _session is None or _paused:
        return
    try:
        _session.show(scene.frame_current)
    except Exception as error:  # a handler must not raise into Blender's frame change
        stop(bpy.context, f"error: Live stopped: {error}")


def start(context):
    """Turns Live on; raises ReactganError (and leaves nothing behind) when it cannot."""
    global _session
    stop(context)
    _session = Session(context)
    bpy.app.handlers.frame_change_post.append(_on_frame_change)
    _session.show(context.scene.frame_current)
    context.window_manager.reactgan_status = (
        f"Live: {_session.target_name} follows {context.scene.reactgan_actor.name} "
        f"({os.path.basename(_session.model.path.rstrip('/'))}, {_session.model.lookahead} frames of look-ahead)")


def stop(context, status=None):
    global _session
    if _on_frame_change in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.remove(_on_frame_change)
    if _session is not None:
        session, _session = _session, None
        session.close()
    if status is not None:
        context.window_manager.reactgan_status = status
        if context.scene.reactgan_live:
            context.scene["reactgan_live"] = False  # without calling the update again


def running():
    return _session is not None


def on_toggle(scene, context):
    """The Live checkbox."""
    if not scene.reactgan_live:
        stop(context, "Live off")
        return
    try:
        start(context)
    except (importer.ReactganError, ValueError, OSError, RuntimeError) as error:
        stop(context, f"error: {error}")


class REACTGAN_OT_bake_live(bpy.types.Operator):
    """Bake the reaction Live shows into an action (the same as Generate with Live's model)"""

    bl_idname = "reactgan.bake_live"
    bl_label = "Bake"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        try:
            message = bake(context)
        except (importer.ReactganError, ValueError, OSError, RuntimeError) as error:
            context.window_manager.reactgan_status = f"error: {error}"
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        context.window_manager.reactgan_status = message
        self.report({"INFO"}, message)
        return {"FINISHED"}


def bake(context):
    """What Generate does for the current action, in process: the actor sampled, B reacted to
    the whole clip by Live's model (offline: the same B as streaming), written with the
    reactor's rig and imported as Generate imports it. Live goes off first."""
    from . import generate

    scene = context.scene
    was_live = scene.reactgan_live
    if was_live:
        scene.reactgan_live = False
    module = load_module(context)
    model = live_model(context, module)
    actor, reactor = scene.reactgan_actor, scene.reactgan_reactor
    if actor is None:
        raise importer.ReactganError("pick the acting armature first")
    with tempfile.TemporaryDirectory(prefix="reactgan-bake-") as work, paused():
        start_frame, end_frame = sampling.action_range(actor, scene)
        job = generate.Job(None, start_frame, end_frame, os.path.join(work, "actor.json"),
                           os.path.join(work, "reaction.glb"))
        sampling.write_sample(job.motion, sampling.sample_armature(scene, actor, start_frame, end_frame))
        clip = module.read_motion(job.motion)
        start_pose, rig_file = None, None
        if reactor is not None:
            start_file, rig_file = os.path.join(work, "start.json"), os.path.join(work, "reactor.fbx")
            sampling.write_sample(start_file, reactor_rig.start_sample(scene, reactor, start_frame))
            start_pose = module.read_motion(start_file).a[0]
            reactor_rig.export_rig(context, reactor, rig_file)
        b = model.react(clip.a, fps=clip.fps, start=start_pose)
        module.write(job.output, clip.a, b, fps=clip.fps, rig=rig_file, contacts=scene.reactgan_contacts)
        message, _name = generate.import_job(context, job, actor.name, reactor.name if reactor else None)
    return message
