# The scene of blender_screenshot.py, in background mode: installs the add-on zip into the user
# scripts folder (BLENDER_USER_SCRIPTS), makes an animated mesh, sets the scene's frame range to
# its animation, makes the mesh active and saves SCENE.blend.
#   blender -b --factory-startup --python blender_screenshot_scene.py -- ADDON.zip INPUT SCENE.blend
# INPUT: an FBX file (imported as it is), or any animation sparsedg.load_sequence reads (a .h5
# of data/, say), which becomes a mesh whose shape keys play its frames one after the other
# (frame f of the scene is frame f - 1 of the input exactly), turned from Y up to Blender's Z up.
import math
import sys

import numpy as np

import bpy

addon_zip, path, blend = sys.argv[sys.argv.index("--") + 1:][:3]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_install(filepath=addon_zip, overwrite=True)
scene = bpy.context.scene
if path.lower().endswith(".fbx"):
    bpy.ops.import_scene.fbx(filepath=path)
    actions = [o.animation_data.action for o in scene.objects if o.animation_data and o.animation_data.action]
    scene.frame_start, scene.frame_end = map(int, actions[0].frame_range)
    mesh = next(o for o in scene.objects if o.type == "MESH")
else:
    bpy.ops.preferences.addon_enable(module="sparsedg_blender")
    from sparsedg_blender import module_loader

    sequence = module_loader.import_sparsedg().load_sequence(path)
    frames, faces = sequence.frames, sequence.faces
    data = bpy.data.meshes.new("Face")
    data.from_pydata(frames[0].tolist(), [], faces.tolist())
    data.update()
    for polygon in data.polygons:
        polygon.use_smooth = True
    mesh = bpy.data.objects.new("Face", data)
    scene.collection.objects.link(mesh)
    mesh.rotation_euler = (math.pi / 2, 0, 0)  # the data's Y up as Blender's Z up
    mesh.shape_key_add(name="Basis")
    for f in range(1, len(frames)):
        key = mesh.shape_key_add(name="frame %d" % f)
        key.data.foreach_set("co", frames[f].astype(np.float32).ravel())
        for frame, value in ((f, 0.0), (f + 1, 1.0), (f + 2, 0.0)):  # scene frame f + 1 shows input frame f
            if frame >= 1:
                key.value = value
                key.keyframe_insert("value", frame=frame)
    scene.frame_start, scene.frame_end = 1, len(frames)
bpy.context.view_layer.objects.active = mesh
mesh.select_set(True)
bpy.ops.wm.save_as_mainfile(filepath=blend)
