"""The pose object: its mesh is the deformation-gradient reconstruction (Result.reconstruct, the
settled pose that `sparsedg reconstruct` writes) of its component weights, recomputed whenever a
weight changes: a slider dragged, a keyed weight at a new frame, set_weights() from a script.
The weights are custom properties "component_00", ... (keyable); depsgraph and frame-change
handlers notice their changes."""
import os

import numpy as np

import bpy

from . import module_loader


def weight_name(k):
    return "component_%02d" % k


def result_path(obj):
    """The absolute path of the result file of `obj` (a decomposed object, its pose object or its
    baked object), or None when it has none."""
    state = obj.sparsedg
    if not state.result_path and state.role in ("SOURCE", "SHAPES") and state.pose:
        state = state.pose.sparsedg
    return bpy.path.abspath(state.result_path) if state.result_path else None


def pose_object(obj):
    """The pose object of `obj`: itself, its pose, or the pose it was baked from; else None."""
    if obj is None:
        return None
    role = obj.sparsedg.role
    if role == "POSE":
        return obj
    if role in ("SOURCE", "SHAPES") and obj.sparsedg.pose and obj.sparsedg.pose.sparsedg.role == "POSE":
        return obj.sparsedg.pose
    return None


# Per pose object (by its pointer, for this session): the result file read, and the weights the
# mesh shows.
_results = {}
_shown = {}


def clear_cache():
    _results.clear()
    _shown.clear()
    _reported.clear()


def remember(pose, result):
    """Uses `result` (just decomposed and saved) for `pose` rather than reading its file again."""
    _results[pose.as_pointer()] = (result_path(pose), result)
    _shown.pop(pose.as_pointer(), None)


def result_of(pose):
    """The sparsedg.Result of a pose object (read from its file once per session)."""
    key = pose.as_pointer()
    path = result_path(pose)
    cached = _results.get(key)
    if cached is None or cached[0] != path:
        if not path or not os.path.exists(path):
            raise FileNotFoundError("the result file of %s is missing: %s" % (pose.name, path))
        cached = (path, module_loader.import_sparsedg().load_result(path))
        _results[key] = cached
        _shown.pop(key, None)
    return cached[1]


def read_weights(pose):
    K = pose.sparsedg.components
    return np.array([float(pose.get(weight_name(k), 0.0)) for k in range(K)])


def make_weight_properties(pose, K, signed):
    """One custom property per component (0 each), with the slider range of the weights the
    decomposition allowed; properties of an earlier, larger decomposition are removed."""
    for key in list(pose.keys()):
        if key.startswith("component_") and key[len("component_"):].isdigit() and int(key[len("component_"):]) >= K:
            del pose[key]
    for k in range(K):
        name = weight_name(k)
        pose[name] = 0.0
        ui = pose.id_properties_ui(name)
        ui.update(min=-10.0, max=10.0, soft_min=-1.0 if signed else 0.0, soft_max=1.0, step=1, precision=3,
                  description="weight of component %d (keyable)" % k)


def show(pose, force=False):
    """Recomputes the pose object's mesh when its weights changed (or `force`)."""
    weights = read_weights(pose)
    key = pose.as_pointer()
    if not force and key in _shown and np.array_equal(_shown[key], weights):
        return False
    x = result_of(pose).reconstruct(weights)
    mesh = pose.data
    if len(mesh.vertices) != len(x):
        raise RuntimeError("%s has %d vertices, its result %d" % (pose.name, len(mesh.vertices), len(x)))
    mesh.vertices.foreach_set("co", x.astype(np.float32).ravel())
    mesh.update()
    _shown[key] = weights
    return True


def set_weights(obj, weights):
    """Sets the weights of the pose of `obj` ({component: weight}, or K weights) and shows the
    reconstruction at once. Returns the pose object."""
    pose = pose_object(obj)
    if pose is None:
        raise ValueError("%s has no SparseDG pose (decompose it first: bpy.ops.sparsedg.decompose)" % obj.name)
    K = pose.sparsedg.components
    items = weights.items() if isinstance(weights, dict) else enumerate(weights)
    values = dict(items)
    if not isinstance(weights, dict) and len(values) != K:
        raise ValueError("%d weights for %d components" % (len(values), K))
    for k, w in values.items():
        if not 0 <= int(k) < K:
            raise ValueError("component %d does not exist (0..%d)" % (k, K - 1))
        pose[weight_name(int(k))] = float(w)
    show(pose)
    return pose


_busy = False


_reported = {}  # pose object -> the error last printed for it (printed once, not at every update)


def show_all(scene):
    """Every pose object of `scene` whose weights changed."""
    global _busy
    if _busy or getattr(bpy.app, "is_job_running", lambda job: False)("RENDER"):
        return
    _busy = True
    try:
        for obj in scene.objects:
            if obj.type == "MESH" and obj.sparsedg.role == "POSE":
                try:
                    show(obj)
                    _reported.pop(obj.as_pointer(), None)
                except (OSError, RuntimeError, ValueError) as error:
                    if _reported.get(obj.as_pointer()) != str(error):
                        print("SparseDG: %s: %s" % (obj.name, error))
                        _reported[obj.as_pointer()] = str(error)
    finally:
        _busy = False


@bpy.app.handlers.persistent
def on_depsgraph_update(scene, depsgraph=None):
    show_all(scene)


@bpy.app.handlers.persistent
def on_frame_change(scene, depsgraph=None):
    show_all(scene)


@bpy.app.handlers.persistent
def on_load(*args):
    clear_cache()


HANDLERS = [
    (bpy.app.handlers.depsgraph_update_post, on_depsgraph_update),
    (bpy.app.handlers.frame_change_post, on_frame_change),
    (bpy.app.handlers.load_post, on_load),
]


def register():
    for handlers, handler in HANDLERS:
        if handler not in handlers:
            handlers.append(handler)


def unregister():
    for handlers, handler in HANDLERS:
        if handler in handlers:
            handlers.remove(handler)
    clear_cache()
