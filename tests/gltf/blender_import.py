# Imports glTF files into Blender as a user would and writes what Blender makes of them.
#   blender -b --factory-startup --python blender_import.py -- FPS OUT_PREFIX FILE.glb|FILE.gltf ...
# For each file i: the scene is emptied, its frame rate set to FPS (Blender's glTF importer maps
# time t to frame t * fps), the file imported with vertex merging off, and then
#   OUT_PREFIX<i>.json  {"objects", "vertices", "shape_keys" (with the basis), "names", "frames",
#                        "materials" (the object's material slots' names), "uv_layers"}
#   OUT_PREFIX<i>.corners  every face corner (loop) of the imported mesh at rest: "x y z u v",
#                        the basis position in Blender's axes (object space) and its UV (first map)
#   OUT_PREFIX<i>.f64   the evaluated mesh of every frame 0 .. frames - 1 in world coordinates,
#                       converted back to glTF's axes, float64 frames x vertices x 3
# frames = the last keyframe + 1 of the imported animation (1 without animation).
import json
import struct
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
fps, prefix, files = int(args[0]), args[1], args[2:]

for index, path in enumerate(files):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = fps
    scene.render.fps_base = 1.0
    # Shading "SMOOTH": the default ("NORMALS") fails on Debian 12 (Blender 3.4.1's importer
    # uses np.bool, which numpy 1.24 removed); it changes only the faces' smooth flag.
    bpy.ops.import_scene.gltf(filepath=path, merge_vertices=False, import_shading="SMOOTH")
    meshes = [o for o in scene.objects if o.type == "MESH"]
    obj = meshes[0]
    keys = obj.data.shape_keys
    names = [kb.name for kb in keys.key_blocks] if keys else []
    last = 0.0
    for datablock in (obj, keys):
        action = datablock.animation_data.action if datablock and datablock.animation_data else None
        if action:
            last = max(last, action.frame_range[1])
    frames = int(round(last)) + 1
    with open(f"{prefix}{index}.f64", "wb") as out:
        for f in range(frames):
            scene.frame_set(f)
            depsgraph = bpy.context.evaluated_depsgraph_get()
            evaluated = obj.evaluated_get(depsgraph)
            mesh = evaluated.to_mesh()
            world = evaluated.matrix_world
            values = []
            for v in mesh.vertices:
                x, y, z = world @ v.co
                values += [x, z, -y]  # Blender +Z up back to glTF's +Y up: (x, y, z) -> (x, z, -y)
            out.write(struct.pack(f"<{len(values)}d", *values))
            evaluated.to_mesh_clear()
    mesh = obj.data
    with open(f"{prefix}{index}.corners", "w") as out:
        uv = mesh.uv_layers[0].data if mesh.uv_layers else None
        for loop in mesh.loops:
            p = mesh.vertices[loop.vertex_index].co
            u, v = uv[loop.index].uv if uv else (float("nan"), float("nan"))
            out.write("%.9f %.9f %.9f %.9f %.9f\n" % (p.x, p.y, p.z, u, v))
    with open(f"{prefix}{index}.json", "w") as out:
        json.dump({"objects": len(meshes), "vertices": len(obj.data.vertices), "shape_keys": len(names),
                   "names": names, "frames": frames, "uv_layers": len(mesh.uv_layers),
                   "materials": [slot.material.name if slot.material else "" for slot in obj.material_slots]}, out)
