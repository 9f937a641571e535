"""The pose object: its mesh is the deformation-gradient reconstruction (Result.reconstruct, the
settled pose that `sparsedg reconstruct` writes) of its component weights, recomputed whenever a
weight changes: a slider dragged or a weight set from a script (the weight property's update
callback), a keyed weight at a new frame (the frame-change handler), set_weights().
The weights are pose.sparsedg.weights[k].value (object_state.py; keyable, weight_path(k)); the
pose is moved by pose.sparsedg.offset (keyable, OFFSET_PATH: a marker fit's translation, 0 else).
A marker fit shows its own pose (mesh IK's, with its carry) through show_fitted()."""
import contextlib
import os

import numpy as np

import bpy

from . import module_loader


def weight_name(k):
    return "component_%02d" % k


def weight_path(k):
    """The data path of component k's weight on the pose object (keyframe_insert, fcurves)."""
    return "sparsedg.weights[%d].value" % k


OFFSET_PATH = "sparsedg.offset"


def result_path(obj):
    """The absolute path of the result file of `obj` (a decomposed object, its pose object or its
    baked object), or None when it has none."""
    state = obj.sparsedg
    if not state.result_path and state.role in ("SOURCE", "SHAPES", "MARKER") and state.pose:
        state = state.pose.sparsedg
    return bpy.path.abspath(state.result_path) if state.result_path else None


def pose_object(obj):
    """The pose object of `obj`: itself, its pose, the pose it was baked from or the pose of a
    marker; else None."""
    if obj is None:
        return None
    role = obj.sparsedg.role
    if role == "POSE":
        return obj
    if role in ("SOURCE", "SHAPES", "MARKER") and obj.sparsedg.pose and obj.sparsedg.pose.sparsedg.role == "POSE":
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
    weights = pose.sparsedg.weights
    return np.array([weights[k].value if k < len(weights) else 0.0 for k in range(pose.sparsedg.components)])


def read_state(pose):
    """What the mesh shows: the weights, then the offset."""
    return np.concatenate([read_weights(pose), np.array(pose.sparsedg.offset[:], dtype=np.float64)])


_quiet = 0  # > 0: weight changes do not update the mesh (the caller shows the pose once)


@contextlib.contextmanager
def quiet():
    global _quiet
    _quiet += 1
    try:
        yield
    finally:
        _quiet -= 1


def make_weight_properties(pose, K):
    """One weight per component, all 0 (those of an earlier decomposition removed)."""
    with quiet():
        weights = pose.sparsedg.weights
        weights.clear()
        for k in range(K):
            weight = weights.add()
            weight.name = weight_name(k)
            weight.value = 0.0
        pose.sparsedg.offset = (0.0, 0.0, 0.0)


def adopt_custom_properties(pose):
    """A pose object of an earlier add-on kept its weights as custom properties "component_00",
    ...: they become its weights (values and keyed curves), and the custom properties go."""
    K = pose.sparsedg.components
    if len(pose.sparsedg.weights) or not K or weight_name(0) not in pose.keys():
        return False
    values = [float(pose.get(weight_name(k), 0.0)) for k in range(K)]
    make_weight_properties(pose, K)
    with quiet():
        for k, value in enumerate(values):
            pose.sparsedg.weights[k].value = value
    action = pose.animation_data.action if pose.animation_data else None
    for k in range(K):
        curve = action.fcurves.find('["%s"]' % weight_name(k)) if action else None
        if curve is not None:
            curve.data_path = weight_path(k)
        if weight_name(k) in pose.keys():
            del pose[weight_name(k)]
    return True


def write_mesh(pose, x):
    mesh = pose.data
    if len(mesh.vertices) != len(x):
        raise RuntimeError("%s has %d vertices, its result %d" % (pose.name, len(mesh.vertices), len(x)))
    mesh.vertices.foreach_set("co", x.astype(np.float32).ravel())
    mesh.update()


def show(pose, force=False):
    """Recomputes the pose object's mesh when its weights or offset changed (or `force`): the
    reconstruction of the weights, moved by the offset."""
    state = read_state(pose)
    key = pose.as_pointer()
    if not force and key in _shown and np.array_equal(_shown[key], state):
        return False
    K = pose.sparsedg.components
    x = result_of(pose).reconstruct(state[:K]) + state[K:]
    write_mesh(pose, x)
    _shown[key] = state
    return True


def show_fitted(pose, weights, offset, x):
    """Shows the pose `x` of a marker fit (mesh IK's, with what its carry adds to the weights'
    pose) and sets its weights and offset, without recomputing the mesh from them."""
    with quiet():
        for k, w in enumerate(weights):
            pose.sparsedg.weights[k].value = w
        pose.sparsedg.offset = tuple(offset)
    write_mesh(pose, x)
    _shown[pose.as_pointer()] = read_state(pose)  # as stored (float32): no recompute from them


def weight_arguments(weights, K):
    """{component: weight} from a dict or K weights, every one checked before any is set:
    ValueError naming the first that is not a component or not a finite number."""
    if isinstance(weights, dict):
        items = list(weights.items())
    else:
        items = list(enumerate(weights))
        if len(items) != K:
            raise ValueError("%d weights for %d components" % (len(items), K))
    values = {}
    for k, w in items:
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)):
            raise ValueError("a component is a whole number, got %r" % (k,))
        if not 0 <= k < K:
            raise ValueError("component %d does not exist (0..%d)" % (k, K - 1))
        try:
            value = float(w)
        except (TypeError, ValueError):
            raise ValueError("component %d: the weight %r is not a number" % (k, w)) from None
        if not np.isfinite(value):
            raise ValueError("component %d: the weight %r is not finite" % (k, w))
        values[int(k)] = value
    return values


def set_weights(obj, weights):
    """Sets the weights of the pose of `obj` ({component: weight}, or K weights) and shows the
    reconstruction at once. All are checked first: on a ValueError none is changed. Returns the
    pose object."""
    pose = pose_object(obj)
    if pose is None:
        raise ValueError("%s has no SparseDG pose (decompose it first: bpy.ops.sparsedg.decompose)" % obj.name)
    K = pose.sparsedg.components
    values = weight_arguments(weights, K)
    if len(pose.sparsedg.weights) < K:
        raise ValueError("%s has %d weights for %d components" % (pose.name, len(pose.sparsedg.weights), K))
    result_of(pose)  # a missing result file fails here, before a weight changes
    with quiet():
        for k, w in values.items():
            pose.sparsedg.weights[k].value = w
    show(pose)
    return pose


def weight_changed(pose):
    """A weight of `pose` was set (a slider, a script): the mesh follows, once per change."""
    if _quiet or pose is None or pose.sparsedg.role != "POSE":
        return
    show_reporting(pose)


_busy = False


_reported = {}  # pose object -> the error last printed for it (printed once, not at every update)


def show_reporting(obj):
    """show(obj); an error is printed (once, not at every update), not raised: the callers are
    handlers and property updates."""
    try:
        show(obj)
        _reported.pop(obj.as_pointer(), None)
    except (OSError, RuntimeError, ValueError) as error:
        if _reported.get(obj.as_pointer()) != str(error):
            print("SparseDG: %s: %s" % (obj.name, error))
            _reported[obj.as_pointer()] = str(error)


def show_all(scene):
    """Every pose object of `scene` whose weights changed."""
    global _busy
    if _busy or getattr(bpy.app, "is_job_running", lambda job: False)("RENDER"):
        return
    _busy = True
    try:
        for obj in scene.objects:
            if obj.type == "MESH" and obj.sparsedg.role == "POSE":
                show_reporting(obj)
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
    for obj in bpy.data.objects:
        if obj.type == "MESH" and obj.sparsedg.role == "POSE":
            adopt_custom_properties(obj)


HANDLERS = [
    (bpy.app.handlers.depsgraph_update_post, on_depsgraph_update),
    (bpy.app.handlers.frame_change_post, on_frame_change),
    (bpy.app.handlers.load_post, on_load),
]


def add_handlers(pairs):
    """Append each (bpy.app.handlers list, function) pair's function once (a reload does not double it)."""
    for handlers, handler in pairs:
        if handler not in handlers:
            handlers.append(handler)


def remove_handlers(pairs):
    for handlers, handler in pairs:
        if handler in handlers:
            handlers.remove(handler)


def register():
    add_handlers(HANDLERS)


def unregister():
    remove_handlers(HANDLERS)
    clear_cache()
