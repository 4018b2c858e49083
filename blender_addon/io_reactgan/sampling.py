# An armature's joints, sampled per frame as world positions in reactgan's frame (metres,
# +Y up, as glTF), with the bones' own names, parents and rest pose: reactgan finds its 15
# joints in them from the hierarchy, as it does for rigs (Rigify, Mixamo, Unreal, ...).
import json


def to_y_up(v):
    """Blender is Z-up; reactgan (and glTF) Y-up: (x, y, z) -> (x, z, -y)."""
    return [v.x, v.z, -v.y]


def bones_parents_first(armature):
    """The pose bones, each after its parent (reactgan reads parents by index)."""
    stack = [bone for bone in reversed(armature.pose.bones) if bone.parent is None]
    ordered = []
    while stack:
        bone = stack.pop()
        ordered.append(bone)
        stack.extend(reversed(bone.children))
    return ordered


def sample_armature(scene, armature, frame_start, frame_end):
    """{"fps", "joint_names", "frames"} for frames frame_start..frame_end (the bones' heads)."""
    bones = bones_parents_first(armature)
    names = [bone.name for bone in bones]
    index = {name: i for i, name in enumerate(names)}
    parents = [index[bone.parent.name] if bone.parent else -1 for bone in bones]
    world = armature.matrix_world
    rest = [to_y_up(world @ bone.bone.head_local) for bone in bones]
    frames = []
    current = scene.frame_current
    try:
        for frame in range(frame_start, frame_end + 1):
            scene.frame_set(frame)
            world = armature.matrix_world
            frames.append([to_y_up(world @ bone.head) for bone in bones])
    finally:
        scene.frame_set(current)
    return {"fps": scene.render.fps / scene.render.fps_base, "joint_names": names,
            "parents": parents, "rest": rest, "frames": frames,
            "source": f"Blender armature {armature.name}"}


def write_sample(path, sample):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(sample, f)


def action_range(armature, scene):
    action = armature.animation_data.action if armature.animation_data else None
    if action:
        start, end = action.frame_range
        return int(round(start)), int(round(end))
    return scene.frame_start, scene.frame_end
