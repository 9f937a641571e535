"""SparseDG for Blender: decompose an animated mesh into sparse localized deformation
components and pose it with one slider per component, live, with the deformation-gradient
reconstruction, or with marker empties that the pose follows (mesh IK) and that bake as keys
(docs/blender.md).

    bpy.ops.sparsedg.decompose(source="Tube", components=10)   # the scene's frame range
    sparsedg_blender.result_path(obj)                # where its result file is
    sparsedg_blender.set_weights(obj, {3: 0.8})      # pose it from a script
    pose.sparsedg.weights[3].value = 0.8             # the same, one weight (weight_path(3) keys it)
    bpy.ops.sparsedg.add_markers()                   # empties on the selected vertices of the pose
    bpy.ops.sparsedg.bake_markers()                  # their fit at every frame as keys
"""
bl_info = {
    "name": "SparseDG",
    "author": "The SparseDG developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > SparseDG",
    "description": "Sparse localized deformation components of a mesh animation, posed live by their weights",
    "doc_url": "https://github.com/sparsedg/sparsedg/blob/main/docs/blender.md",
    "category": "Animation",
}

if "bpy" in locals():  # a reload (F3 > Reload Scripts)
    import importlib

    for _name in ("module_loader", "frame_sampling", "object_state", "live_pose", "decomposition_job",
                  "settings_properties", "decompose_operator", "pose_operators", "marker_rig", "marker_bake", "panel"):
        if _name in locals():
            importlib.reload(locals()[_name])

import bpy  # noqa: E402

from . import decompose_operator, live_pose, marker_bake, marker_rig, object_state, panel, pose_operators  # noqa: E402
from .live_pose import result_path, set_weights, weight_path  # noqa: E402,F401

__all__ = ["result_path", "set_weights", "weight_path", "register", "unregister"]

_PARTS = [object_state, live_pose, decompose_operator, pose_operators, marker_rig, marker_bake, panel]


def register():
    for part in _PARTS:
        part.register()


def unregister():
    for part in reversed(_PARTS):
        part.unregister()
