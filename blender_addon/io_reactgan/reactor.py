# The reactor's own character: its rig goes to reactgan (as an FBX, which keeps Blender's
# axes and bind pose), its pose at the actor's first frame is B's start state, and the
# reaction reactgan retargets onto that rig comes back as a new action on the reactor.
import bpy

from . import importer, sampling


def export_rig(context, reactor, path):
    """Writes the reactor's armature (rest pose, no animation) as FBX for reactgan --rig."""
    selected = [o for o in context.view_layer.objects if o.select_get()]
    active = context.view_layer.objects.active
    pose_position = reactor.data.pose_position
    # The FBX exporter writes the bones as posed now; Assimp reads those transforms as the
    # rig's rest. Rest position makes them the rest pose, which the reaction comes back on.
    reactor.data.pose_position = "REST"
    context.view_layer.update()
    try:
        for obj in context.view_layer.objects:
            obj.select_set(obj == reactor)
        context.view_layer.objects.active = reactor
        bpy.ops.export_scene.fbx(filepath=path, use_selection=True, object_types={"ARMATURE"},
                                 add_leaf_bones=False, bake_anim=False)
    finally:
        for obj in context.view_layer.objects:
            obj.select_set(obj in selected)
        context.view_layer.objects.active = active
        reactor.data.pose_position = pose_position
        context.view_layer.update()


def start_sample(scene, reactor, frame):
    """The reactor's joints at `frame` as one-frame named-joint JSON (react --start)."""
    return sampling.sample_armature(scene, reactor, frame, frame)


def bones_parents_first(armature):
    """The armature's bones (rest data), each after its parent."""
    order, pending = [], [b for b in armature.data.bones if b.parent is None]
    while pending:
        bone = pending.pop(0)
        order.append(bone)
        pending.extend(bone.children)
    return order


def _source_bone(source, name):
    """The imported B bone for a reactor bone: reactgan prefixes its joints with 'B_'."""
    for candidate in ("B_" + name, name):
        if candidate in source.pose.bones:
            return source.pose.bones[candidate]
    return None


def _posed_targets(source, reactor):
    """Armature-space matrices for the reactor's bones at the current frame: each matched
    bone's head goes where its imported twin's is, turned from its rest orientation as the
    twin turns from its own (reactgan keeps the rig's rest pose, but may move the whole
    rest to the origin, so only orientations are compared); unmatched bones follow their
    parent at rest."""
    from mathutils import Matrix

    to_reactor = reactor.matrix_world.inverted()
    targets = {}
    for bone in bones_parents_first(reactor):
        twin = _source_bone(source, bone.name)
        if twin is not None:
            twin_rest = (source.matrix_world @ twin.bone.matrix_local).to_3x3().normalized()
            own_rest = (reactor.matrix_world @ bone.matrix_local).to_3x3().normalized()
            posed = source.matrix_world @ twin.matrix
            rotation = posed.to_3x3().normalized() @ twin_rest.inverted() @ own_rest
            world = Matrix.Translation(posed.translation) @ rotation.to_4x4()
            targets[bone.name] = to_reactor @ world
        elif bone.parent is not None:
            parent_rest = bone.parent.matrix_local
            targets[bone.name] = targets[bone.parent.name] @ parent_rest.inverted() @ bone.matrix_local
        else:
            targets[bone.name] = bone.matrix_local.copy()
    return targets


def basis(bone, targets):
    """The pose bone's matrix_basis that puts it at targets[bone.name]."""
    if bone.parent is None:
        return bone.matrix_local.inverted() @ targets[bone.name]
    rest_relative = bone.parent.matrix_local.inverted() @ bone.matrix_local
    return rest_relative.inverted() @ targets[bone.parent.name].inverted() @ targets[bone.name]


# The rig Rigify generates: its DEF- bones (which reactgan maps) are driven by constraints
# from the controls, so keys on DEF- bones do nothing. The reaction is baked onto the FK
# controls (arms and legs switched to FK), each control posed so that the DEF- bone it
# drives lands where the reaction puts it; parents first.
RIGIFY_FK_CONTROLS = [("torso", "DEF-spine"), ("hips", "DEF-spine"), ("chest", "DEF-spine.003"),
                      ("neck", "DEF-spine.004"), ("head", "DEF-spine.006")]
for _side in ("L", "R"):
    RIGIFY_FK_CONTROLS += [(control % _side, deform % _side) for control, deform in (
        ("shoulder.%s", "DEF-shoulder.%s"), ("upper_arm_fk.%s", "DEF-upper_arm.%s"),
        ("forearm_fk.%s", "DEF-forearm.%s"), ("hand_fk.%s", "DEF-hand.%s"),
        ("thigh_fk.%s", "DEF-thigh.%s"), ("shin_fk.%s", "DEF-shin.%s"),
        ("foot_fk.%s", "DEF-foot.%s"))]
RIGIFY_IK_FK_SWITCHES = ["upper_arm_parent.L", "upper_arm_parent.R", "thigh_parent.L", "thigh_parent.R"]


def is_rigify_control_rig(armature):
    """Whether the armature is a rig Rigify generated (with its FK controls)."""
    bones = armature.pose.bones
    return armature.data.get("rig_id") is not None and all(
        c in bones and d in bones for c, d in RIGIFY_FK_CONTROLS)


def _key(pose_bone, frame):
    rotation = {"QUATERNION": "rotation_quaternion", "AXIS_ANGLE": "rotation_axis_angle"}.get(
        pose_bone.rotation_mode, "rotation_euler")
    for path in ("location", rotation, "scale"):
        pose_bone.keyframe_insert(path, frame=frame, group=pose_bone.name)


def _pose_rigify_controls(context, reactor, targets, frame):
    """Poses and keys the FK controls (IK switched to FK) so that their DEF- bones reach
    targets (armature-space matrices per bone name)."""
    for switch in RIGIFY_IK_FK_SWITCHES:
        reactor.pose.bones[switch]["IK_FK"] = 1.0  # Rigify: 1 is FK
        reactor.pose.bones[switch].keyframe_insert('["IK_FK"]', frame=frame, group=switch)
    for control, deform in RIGIFY_FK_CONTROLS:
        pose_bone = reactor.pose.bones[control]
        rest = reactor.data.bones[deform].matrix_local.inverted() @ reactor.data.bones[control].matrix_local
        pose_bone.matrix = targets[deform] @ rest
        context.view_layer.update()  # the next control is posed under this one's new pose
        _key(pose_bone, frame)


def transfer_action(scene, source, reactor, frame_start, frame_end):
    """Bakes the imported reaction `source` onto `reactor` as a new action named after it;
    the reactor's previous action stays in the file (fake user). Returns the action. A rig
    Rigify generated gets the reaction on its FK controls (RIGIFY_FK_CONTROLS)."""
    if reactor.animation_data is None:
        reactor.animation_data_create()
    previous = reactor.animation_data.action
    if previous is not None:
        previous.use_fake_user = True
    action = bpy.data.actions.new(reactor.name + "_reaction")
    reactor.animation_data.action = action
    matched = [b for b in reactor.data.bones if _source_bone(source, b.name) is not None]
    if not matched:
        raise importer.ReactganError(f"no bone of {reactor.name} came back from reactgan")
    current = scene.frame_current
    rigify = is_rigify_control_rig(reactor)
    try:
        for frame in range(frame_start, frame_end + 1):
            scene.frame_set(frame)
            targets = _posed_targets(source, reactor)
            if rigify:
                _pose_rigify_controls(bpy.context, reactor, targets, frame)
                continue
            for bone in reactor.data.bones:
                pose_bone = reactor.pose.bones[bone.name]
                pose_bone.rotation_mode = "QUATERNION"
                pose_bone.matrix_basis = basis(bone, targets)
                for path in ("location", "rotation_quaternion", "scale"):
                    pose_bone.keyframe_insert(path, frame=frame, group=bone.name)
    finally:
        scene.frame_set(current)
    return action
