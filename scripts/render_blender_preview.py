# Renders what the add-on imports, for the README: Blender (headless), Cycles on the CPU.
# blender -b --factory-startup -noaudio --python-exit-code 1 --python scripts/render_blender_preview.py -- \
#   --zip build/io_reactgan.zip --input FILE.glb|FILE_A.bvh --frame N --out docs/images/NAME.png
#   [--binary build/bin/reactgan --generate]   (import A only and Generate B with the add-on)
import argparse
import math
import sys

import bpy
from mathutils import Vector

parser = argparse.ArgumentParser()
parser.add_argument("--zip", required=True)
parser.add_argument("--input", required=True)
parser.add_argument("--out", required=True)
parser.add_argument("--frame", type=int, default=8)
parser.add_argument("--binary", default="")
parser.add_argument("--generate", action="store_true")
args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:])

bpy.ops.preferences.addon_install(filepath=args.zip, overwrite=True)
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_enable(module="io_reactgan")
bpy.context.preferences.addons["io_reactgan"].preferences.binary_path = args.binary
bpy.ops.import_scene.reactgan(filepath=args.input)
if args.generate:
    for obj in [bpy.data.objects["B"], *bpy.data.objects["B"].children]:
        bpy.data.objects.remove(obj, do_unlink=True)
    bpy.context.scene.reactgan_actor = bpy.data.objects["A"]
    bpy.ops.reactgan.generate()
scene = bpy.context.scene
scene.frame_set(args.frame)

# Frame both characters: a camera from the front-side, a sun, a floor.
points = [o.matrix_world @ Vector(c) for o in scene.objects if o.type == "MESH" for c in o.bound_box]
low = Vector((min(p.x for p in points), min(p.y for p in points), min(p.z for p in points)))
high = Vector((max(p.x for p in points), max(p.y for p in points), max(p.z for p in points)))
centre = (low + high) / 2
bpy.ops.mesh.primitive_plane_add(size=20, location=(centre.x, centre.y, low.z))
floor = bpy.context.object
floor.data.materials.append(bpy.data.materials.new("floor"))
floor.data.materials[0].diffuse_color = (0.8, 0.8, 0.78, 1)
bpy.ops.object.light_add(type="SUN", rotation=(math.radians(40), math.radians(10), math.radians(30)))
bpy.context.object.data.energy = 3
camera_data = bpy.data.cameras.new("camera")
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
distance = 2.2 * max((high - low).length, 1.5)
camera.location = centre + Vector((0.35, -1.0, 0.35)).normalized() * distance
camera.rotation_euler = (centre - camera.location).to_track_quat("-Z", "Y").to_euler()
scene.camera = camera
scene.world = bpy.data.worlds.new("world")
scene.world.color = (0.9, 0.92, 0.95)
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 32
scene.cycles.use_denoising = False  # Debian builds Cycles without OpenImageDenoise
scene.render.resolution_x, scene.render.resolution_y = 800, 450
scene.render.filepath = args.out
bpy.ops.render.render(write_still=True)
print("rendered", args.out)
