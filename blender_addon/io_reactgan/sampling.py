# An armature's joints, sampled per frame as world positions in reactgan's frame (metres,
# +Y up, as glTF), with the bones' own names: reactgan maps them onto its 15 joints with
# the same name table it uses for rigs (Mixamo, Rigify, CMU, Unreal-style names).
import json


def to_y_up(v):
    """Blender is Z-up; reactgan (and glTF) Y-up: (x, y, z) -> (x, z, -y)."""
    return [v.x, v.z, -v.y]


def sample_armature(scene, armature, frame_start, frame_end):
    """{"fps", "joint_names", "frames"} for frames frame_start..frame_end (the bones' heads)."""
    names = [bone.name for bone in armature.pose.bones]
    frames = []
    current = scene.frame_current
    try:
        for frame in range(frame_start, frame_end + 1):
            scene.frame_set(frame)
            world = armature.matrix_world
            frames.append([to_y_up(world @ bone.head) for bone in armature.pose.bones])
    finally:
        scene.frame_set(current)
    return {"fps": scene.render.fps / scene.render.fps_base, "joint_names": names, "frames": frames,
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
