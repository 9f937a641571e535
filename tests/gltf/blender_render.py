# Renders one frame of a glTF file as Blender shows it after import (Workbench engine).
#   blender -b --factory-startup --python blender_render.py -- FPS FRAME OUT.png FILE.glb [WIDTH HEIGHT]
# Needs an OpenGL context: run under xvfb-run without a display. The camera is orthographic and
# looks at the mesh from glTF's +Z (Blender's -Y), framing its bounding box at that frame.
import sys

import bpy
from mathutils import Vector

args = sys.argv[sys.argv.index("--") + 1:]
fps, frame, out, path = int(args[0]), int(args[1]), args[2], args[3]
width, height = (int(args[4]), int(args[5])) if len(args) >= 6 else (960, 720)

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = fps
# Shading "SMOOTH": Blender 3.4.1's default ("NORMALS") fails with Debian 12's numpy (np.bool).
bpy.ops.import_scene.gltf(filepath=path, merge_vertices=False, import_shading="SMOOTH")
obj = [o for o in scene.objects if o.type == "MESH"][0]
for polygon in obj.data.polygons:
    polygon.use_smooth = True  # normals from the posed mesh
scene.frame_set(frame)

depsgraph = bpy.context.evaluated_depsgraph_get()
evaluated = obj.evaluated_get(depsgraph)
corners = [evaluated.matrix_world @ v.co for v in evaluated.to_mesh().vertices]
low = Vector([min(c[i] for c in corners) for i in range(3)])
high = Vector([max(c[i] for c in corners) for i in range(3)])
centre, size = (low + high) / 2, high - low

camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
scene.collection.objects.link(camera)
camera.data.type = "ORTHO"
camera.data.ortho_scale = 1.08 * max(size.x, size.z * width / height)
camera.location = centre + Vector((0, -3 * max(size) - 1, 0))
camera.rotation_euler = (1.5707963, 0, 0)
camera.data.clip_end = 10 * max(size) + 10
scene.camera = camera

scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "STUDIO"
scene.display.shading.color_type = "SINGLE"
scene.display.shading.single_color = (0.8, 0.62, 0.5)
scene.display.shading.show_cavity = True
scene.world = bpy.data.worlds.new("world")
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
scene.render.film_transparent = False
scene.render.image_settings.file_format = "PNG"
scene.render.filepath = out
bpy.ops.render.render(write_still=True)

# How much of the picture is the mesh: the share of pixels unlike the corner's background.
import numpy as np

image = bpy.data.images.load(out)
pixels = np.array(image.pixels[:]).reshape(height, width, 4)[:, :, :3]
background = pixels[0, 0]
share = float(np.mean(np.abs(pixels - background).max(axis=2) > 0.02))
print(f"SPARSEDG_RENDER foreground {share:.4f}")
