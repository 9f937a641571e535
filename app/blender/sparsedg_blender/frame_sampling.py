"""The add-on's input: the active mesh object's animation over the scene's frame range, as the
evaluated mesh of every frame (armature, shape keys, modifiers), in the object's own
coordinates (its object transform, and so any parent's motion, is not part of it)."""
import numpy as np

import bpy


class SamplingError(Exception):
    pass


def evaluated_positions(obj, depsgraph):
    """V x 3 float64: the evaluated mesh's vertices in object space."""
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        co = np.empty(3 * len(mesh.vertices), dtype=np.float32)
        mesh.vertices.foreach_get("co", co)
    finally:
        evaluated.to_mesh_clear()
    return co.reshape(-1, 3).astype(np.float64)


def evaluated_triangles(obj, depsgraph):
    """M x 3 int32: the triangles of the evaluated mesh (its polygons' tessellation)."""
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        mesh.calc_loop_triangles()
        tris = np.empty(3 * len(mesh.loop_triangles), dtype=np.int32)
        mesh.loop_triangles.foreach_get("vertices", tris)
    finally:
        evaluated.to_mesh_clear()
    return tris.reshape(-1, 3)


def sample_frames(context, obj, progress=None):
    """(frames F x V x 3, faces M x 3, frame numbers, first mesh) over scene.frame_start ..
    frame_end (every frame_step-th). The triangles are those of the first frame, and the first
    mesh is a copy of its evaluated mesh (polygons, UVs, materials; a new mesh datablock without
    users); every frame must have its vertex count. `progress(i, n)` is called per frame. The
    scene is back at its current frame afterwards."""
    if obj is None or obj.type != "MESH":
        raise SamplingError("select a mesh object (the active object is %s)" % ("none" if obj is None else obj.type.lower()))
    scene = context.scene
    numbers = list(range(scene.frame_start, scene.frame_end + 1, max(scene.frame_step, 1)))
    if len(numbers) < 2:
        raise SamplingError("the scene's frame range has %d frame(s); a decomposition needs at least 2" % len(numbers))
    current = scene.frame_current, scene.frame_subframe
    frames, faces, first = [], None, None
    try:
        for i, number in enumerate(numbers):
            scene.frame_set(number)
            depsgraph = context.evaluated_depsgraph_get()
            if faces is None:
                faces = evaluated_triangles(obj, depsgraph)
                first = bpy.data.meshes.new_from_object(obj.evaluated_get(depsgraph))
            x = evaluated_positions(obj, depsgraph)
            if frames and len(x) != len(frames[0]):
                raise SamplingError("the evaluated mesh has %d vertices at frame %d and %d at frame %d: a modifier changes "
                                    "the topology" % (len(x), number, len(frames[0]), numbers[0]))
            frames.append(x)
            if progress:
                progress(i + 1, len(numbers))
    except BaseException:
        if first is not None:
            bpy.data.meshes.remove(first)
        raise
    finally:
        scene.frame_set(current[0], subframe=current[1])
    if len(faces) == 0:
        bpy.data.meshes.remove(first)
        raise SamplingError("the mesh has no faces")
    return np.array(frames), faces, numbers, first
