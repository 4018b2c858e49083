# A stickman mesh skinned to an armature: a thin four-sided prism per bone, each vertex in
# its bone's vertex group, so BVH armatures (which carry no mesh) show in every viewport
# and render like the glTF files' stickmen.
import bpy
from mathutils import Vector

RED = (0.8, 0.1, 0.1, 1.0)
BLUE = (0.1, 0.25, 0.85, 1.0)
GREEN = (0.1, 0.7, 0.2, 1.0)


def material(name, color):
    mat = bpy.data.materials.get(name) or bpy.data.materials.new(name)
    mat.diffuse_color = color
    mat.use_nodes = True
    principled = mat.node_tree.nodes.get("Principled BSDF")
    if principled:
        principled.inputs["Base Color"].default_value = color
    return mat


def add_stickman(armature_object, name, color, radius=0.025):
    """Creates NAME (a mesh object) parented to armature_object, deformed by it: as in
    reactgan's glTF files, a stick from each joint to its parent joint (moved by the
    parent), a stick to each end site, and a ball at every joint."""
    vertices, faces, groups = [], [], []

    def stick(start, end, group):
        axis = end - start
        if axis.length < 1e-4:
            return
        side = axis.orthogonal().normalized() * radius
        other = axis.normalized().cross(side)
        base = len(vertices)
        for point in (start, end):
            for offset in (side, other, -side, -other):
                vertices.append(point + offset)
        for k in range(4):
            a, b = base + k, base + (k + 1) % 4
            faces.append((a, b, b + 4, a + 4))
        faces.append((base + 3, base + 2, base + 1, base))
        faces.append((base + 4, base + 5, base + 6, base + 7))
        groups.append((group, range(base, base + 8)))

    def ball(centre, group):
        first = len(vertices)
        for direction in (Vector((1, 0, 0)), Vector((0, 1, 0)), Vector((0, 0, 1))):
            vertices.extend((centre + 1.6 * radius * direction, centre - 1.6 * radius * direction))
        x, nx, y, ny, z, nz = range(first, first + 6)
        faces.extend([(x, y, z), (y, nx, z), (nx, ny, z), (ny, x, z),
                      (y, x, nz), (nx, y, nz), (ny, nx, nz), (x, ny, nz)])
        groups.append((group, range(first, first + 6)))

    for bone in armature_object.data.bones:
        head = Vector(bone.head_local)
        ball(head, bone.name)
        if bone.parent:
            stick(Vector(bone.parent.head_local), head, bone.parent.name)
        if not bone.children:  # the end site
            stick(head, Vector(bone.tail_local), bone.name)
            ball(Vector(bone.tail_local), bone.name)
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([armature_object.matrix_world @ v for v in vertices], [], faces)
    mesh.materials.append(material(name, color))
    obj = bpy.data.objects.new(name, mesh)
    armature_object.users_collection[0].objects.link(obj)
    for bone_name, indices in groups:
        group = obj.vertex_groups.get(bone_name) or obj.vertex_groups.new(name=bone_name)
        group.add(list(indices), 1.0, "REPLACE")
    obj.parent = armature_object
    obj.matrix_parent_inverse = armature_object.matrix_world.inverted()
    modifier = obj.modifiers.new("Armature", "ARMATURE")
    modifier.object = armature_object
    return obj
