# Renders OBJ files one above the other, seen from the front with an orthographic camera
# (Blender's Workbench engine, headless): a quick look at frames of a sequence, or at poses
# exported from the studio or the CLI, side by side with the same scale.
#
#   blender -b --factory-startup --python scripts/render_obj_stack.py -- OUT.png A.obj [B.obj ...]
#
# docs/studio.md's picture of the bundled example's frames 0 and 100 was made with
#   ... -- docs/screenshots/example-branch-frames.png resources/example/frame_000.obj resources/example/frame_100.obj
import math
import sys

import bpy
import mathutils

args = sys.argv[sys.argv.index("--") + 1:]
out, files = args[0], args[1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
objects = []
for path in files:
    bpy.ops.wm.obj_import(filepath=path)  # OBJ's +Y up becomes Blender's +Z up
    objects.append(bpy.context.selected_objects[0])
bpy.context.view_layer.update()

# The same vertical room for each: the tallest one's height and 35% more.
def bounds(obj):
    return [obj.matrix_world @ mathutils.Vector(c) for c in obj.bound_box]
height = max(max(v.z for v in bounds(o)) - min(v.z for v in bounds(o)) for o in objects)
width = max(max(v.x for v in bounds(o)) - min(v.x for v in bounds(o)) for o in objects)
step = 1.35 * height
for i, obj in enumerate(objects):
    obj.location.z -= i * step
bpy.context.view_layer.update()
points = [v for o in objects for v in bounds(o)]
centre = mathutils.Vector([(max(p[a] for p in points) + min(p[a] for p in points)) / 2 for a in range(3)])

scene = bpy.context.scene
scene.render.engine = "BLENDER_WORKBENCH"
scene.render.resolution_x = 640
scene.render.resolution_y = max(1, round(640 * step * len(objects) / (1.2 * width)))
camera = bpy.data.cameras.new("camera")
camera.type = "ORTHO"
camera.ortho_scale = 1.2 * max(width, step * len(objects))
camera_object = bpy.data.objects.new("camera", camera)
scene.collection.objects.link(camera_object)
scene.camera = camera_object
camera_object.location = (centre.x, centre.y - 100 * width, centre.z)  # in front, looking along +Y
camera_object.rotation_euler = (math.pi / 2, 0, 0)
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
