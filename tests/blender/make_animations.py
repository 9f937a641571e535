# Builds the producer test's animations in Blender and exports them (FBX, glTF, Collada), with
# Blender's own evaluated meshes per frame as OBJ, for tests/blender/test_blender_import.cpp.
#
#   blender -b --factory-startup --python make_animations.py -- OUTPUT_FOLDER
#
# OUTPUT_FOLDER/
#   skin.fbx skin.gltf(+.bin) skin.glb skin.dae   a skinned cylinder: 12 x 16 vertices and two
#                                                 caps, 3 bones, 20 frames, two materials (Assimp
#                                                 splits the mesh per material), a UV seam
#   morph.fbx morph.gltf(+.bin) morph.glb          a grid with two animated shape keys, 20 frames
#   still.fbx                                      the cylinder without any animation
#   skin_blender/frame_NN.obj, morph_blender/...   Blender's evaluated meshes of frames 0..20 in
#                                                  world space (Blender's Z-up metres), vertices only
#   skin_blender/corners.txt                       every face corner (loop) of the evaluated tube at
#                                                  the first frame (1): "x y z u v", world space and
#                                                  its UV map (tests/blender/test_blender_surface.cpp)
# No morph-target Collada file: Assimp 5.2 cannot read Collada morph controllers (Blender's or
# any), which tests/io/test_assimp_importer.cpp checks is a clear error.
import math
import os
import shutil
import sys

import bpy

FRAMES = 20
RINGS, SEGMENTS, RADIUS, HEIGHT = 12, 16, 0.5, 3.0

out = sys.argv[sys.argv.index("--") + 1]
shutil.rmtree(out, ignore_errors=True)  # nothing stale from an earlier run
os.makedirs(out)

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 24
scene.frame_start, scene.frame_end = 1, FRAMES


def cylinder():
    verts, faces = [], []
    for r in range(RINGS):
        z = HEIGHT * r / (RINGS - 1)
        for s in range(SEGMENTS):
            a = 2 * math.pi * s / SEGMENTS
            verts.append((RADIUS * math.cos(a), RADIUS * math.sin(a), z))
    for r in range(RINGS - 1):
        for s in range(SEGMENTS):
            a, b = r * SEGMENTS + s, r * SEGMENTS + (s + 1) % SEGMENTS
            faces.append((a, b, b + SEGMENTS, a + SEGMENTS))
    bottom, top = len(verts), len(verts) + 1
    verts += [(0, 0, 0), (0, 0, HEIGHT)]
    for s in range(SEGMENTS):
        faces.append((bottom, (s + 1) % SEGMENTS, s))
        last = (RINGS - 1) * SEGMENTS
        faces.append((top, last + s, last + (s + 1) % SEGMENTS))
    mesh = bpy.data.meshes.new("Tube")
    mesh.from_pydata(verts, [], faces)
    mesh.update()
    # A cylindrical UV map: its seam at s = 0 splits vertices in every exporter.
    uv = mesh.uv_layers.new(name="UVMap")
    for poly in mesh.polygons:
        for li in poly.loop_indices:
            x, y, z = mesh.vertices[mesh.loops[li].vertex_index].co
            u = (math.atan2(y, x) / (2 * math.pi)) % 1.0
            uv.data[li].uv = (u, z / HEIGHT)
    # Two materials, lower and upper half: Assimp splits the mesh into one piece per material.
    for name in ("Lower", "Upper"):
        mesh.materials.append(bpy.data.materials.new(name))
    for poly in mesh.polygons:
        poly.material_index = 1 if poly.center.z > HEIGHT / 2 else 0
    return bpy.data.objects.new("Tube", mesh)


def skinned_tube():
    tube = cylinder()
    scene.collection.objects.link(tube)
    arm_data = bpy.data.armatures.new("Rig")
    rig = bpy.data.objects.new("Rig", arm_data)
    scene.collection.objects.link(rig)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    names = ["Root", "Mid", "Tip"]
    parent = None
    for i, name in enumerate(names):
        bone = arm_data.edit_bones.new(name)
        bone.head, bone.tail = (0, 0, i * 1.0), (0, 0, (i + 1) * 1.0)
        if parent:
            bone.parent, bone.use_connect = parent, True
        parent = bone
    bpy.ops.object.mode_set(mode="OBJECT")
    # Smooth weights by height, at most two bones per vertex, normalised.
    groups = [tube.vertex_groups.new(name=n) for n in names]
    for v in tube.data.vertices:
        t = min(max(v.co.z - 0.5, 0.0), 1.999)  # bone centres at 0.5, 1.5, 2.5
        i = int(t)
        f = t - i
        groups[i].add([v.index], 1 - f, "REPLACE")
        groups[i + 1].add([v.index], f, "REPLACE")
    tube.parent = rig
    tube.modifiers.new("Armature", "ARMATURE").object = rig
    # Keys at different frames per bone (exporters bake them to every frame).
    for bone, keys in zip(rig.pose.bones, [[(1, 0), (20, 25)], [(1, 0), (8, 40), (20, -30)], [(1, 0), (12, 60), (20, 10)]]):
        bone.rotation_mode = "XYZ"
        for frame, degrees in keys:
            bone.rotation_euler = (math.radians(degrees), 0, math.radians(degrees / 3))
            bone.keyframe_insert("rotation_euler", frame=frame)
    # The rig itself moves too: a node above the bones.
    for frame, x in [(1, 0.0), (20, 0.8)]:
        rig.location = (x, 0.2 * x, 0)
        rig.keyframe_insert("location", frame=frame)
    return tube, rig


def morph_grid():
    n = 9
    verts = [((i - n // 2) * 0.25, (j - n // 2) * 0.25, 0.0) for j in range(n) for i in range(n)]
    faces = [(j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i) for j in range(n - 1) for i in range(n - 1)]
    mesh = bpy.data.meshes.new("Sheet")
    mesh.from_pydata(verts, [], faces)
    mesh.update()
    grid = bpy.data.objects.new("Sheet", mesh)
    scene.collection.objects.link(grid)
    grid.location = (0.5, -0.25, 1.0)  # the node's transform applies to a morph-target mesh
    grid.shape_key_add(name="Basis")
    bump, twist = grid.shape_key_add(name="Bump"), grid.shape_key_add(name="Twist")
    for i, v in enumerate(mesh.vertices):
        x, y, _ = v.co
        bump.data[i].co.z = 0.6 * math.exp(-4 * (x * x + y * y))
        twist.data[i].co.z = 0.3 * x * y
        twist.data[i].co.x = x + 0.1 * y
    for key, frames in [(bump, [(1, 0.0), (10, 1.0), (20, 0.3)]), (twist, [(1, 0.0), (6, 0.5), (20, 1.0)])]:
        for frame, value in frames:
            key.value = value
            key.keyframe_insert("value", frame=frame)
    return grid


def write_evaluated(obj, folder):
    os.makedirs(folder, exist_ok=True)
    for frame in range(0, FRAMES + 1):  # frame 0 too: exporters may start there
        scene.frame_set(frame)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        world = evaluated.matrix_world
        with open(os.path.join(folder, "frame_%02d.obj" % frame), "w") as f:
            for v in mesh.vertices:
                p = world @ v.co
                f.write("v %.9f %.9f %.9f\n" % (p.x, p.y, p.z))
        evaluated.to_mesh_clear()
    scene.frame_set(1)


def write_corners(obj, path, frame):
    scene.frame_set(frame)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    world = evaluated.matrix_world
    uv = mesh.uv_layers.active.data
    with open(path, "w") as f:
        for loop in mesh.loops:
            p = world @ mesh.vertices[loop.vertex_index].co
            u, v = uv[loop.index].uv
            f.write("%.9f %.9f %.9f %.9f %.9f\n" % (p.x, p.y, p.z, u, v))
    evaluated.to_mesh_clear()
    scene.frame_set(1)


def select_only(objects):
    bpy.ops.object.select_all(action="DESELECT")
    for o in objects:
        o.select_set(True)
    bpy.context.view_layer.objects.active = objects[0]


def export_fbx(path):
    bpy.ops.export_scene.fbx(filepath=path, use_selection=True, bake_anim=True, bake_anim_simplify_factor=0.0,
                             bake_anim_use_all_actions=False, bake_anim_use_nla_strips=False, add_leaf_bones=False)


def export_gltf(path, fmt):
    bpy.ops.export_scene.gltf(filepath=path, export_format=fmt, use_selection=True, export_animations=True,
                              export_force_sampling=True, export_optimize_animation_size=False)


tube, rig = skinned_tube()
write_evaluated(tube, os.path.join(out, "skin_blender"))
write_corners(tube, os.path.join(out, "skin_blender", "corners.txt"), scene.frame_start)
select_only([rig, tube])
export_fbx(os.path.join(out, "skin.fbx"))
export_gltf(os.path.join(out, "skin.gltf"), "GLTF_SEPARATE")
export_gltf(os.path.join(out, "skin.glb"), "GLB")
bpy.ops.wm.collada_export(filepath=os.path.join(out, "skin.dae"), selected=True, include_armatures=True,
                          include_animations=True, export_animation_type_selection="sample", sampling_rate=1,
                          triangulate=True)

grid = morph_grid()
write_evaluated(grid, os.path.join(out, "morph_blender"))
select_only([grid])
export_fbx(os.path.join(out, "morph.fbx"))
export_gltf(os.path.join(out, "morph.gltf"), "GLTF_SEPARATE")
export_gltf(os.path.join(out, "morph.glb"), "GLB")

# An FBX without animation: a static copy of the tube.
still = bpy.data.objects.new("Still", tube.data.copy())
scene.collection.objects.link(still)
select_only([still])
bpy.ops.export_scene.fbx(filepath=os.path.join(out, "still.fbx"), use_selection=True, bake_anim=False)
print("make_animations: wrote", sorted(os.listdir(out)))
