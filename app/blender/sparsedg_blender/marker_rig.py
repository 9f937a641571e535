"""A posing rig of empties: markers on vertices of a pose object, the pose fitted to them.

A marker is an empty (role MARKER) in the pose object's marker collection (pose.sparsedg.markers,
"<pose> markers"), parented to the pose object, with its vertex in marker_vertex. Its target is
where the empty is in the pose object's coordinates, the reference placement that
Result.fit(handles=...) takes. The markers are the empties in that collection: deleting one
removes its marker.

When a marker moves (the depsgraph handler compares each following pose's targets with those it
last fitted), the pose is fitted with the module's handle fit, mesh IK (fit/mesh_ik.h): the
weights and the positions together, the markers met exactly, the rest carried over the surface.
The mesh shows the fit's pose; the weights take the fit's weights and the offset its
translation (what keys of the weights and the offset reproduce, marker_bake.py).

Interactively the fits run on a worker thread (the module releases the GIL), one at a time and
never re-entrant: while an empty moves, a preview fit from the weights shown (one start, about a
third of the cost); once the targets have stood still for SETTLE_SECONDS, the full fit (mesh
IK's candidate starts, so the settled pose does not depend on the path of the drag). In
background mode (no event loop for the timer) the handler fits at once, in full.
docs/blender.md, "Posing with empties", has the costs measured."""
import threading
import time

import numpy as np

import bpy

from . import live_pose

SETTLE_SECONDS = 0.3   # the targets still for this long: the full fit replaces the preview
POLL_SECONDS = 0.03    # the timer's period while a fit is pending or running


def vertex_marker_name(pose, vertex):
    return "%s vertex %d" % (pose.name, vertex)


def marker_empties(pose):
    """The marker empties of `pose`, sorted by name (the first of two on one vertex counts)."""
    collection = pose.sparsedg.markers
    if collection is None:
        return []
    return sorted((o for o in collection.objects if o.type == "EMPTY" and o.sparsedg.role == "MARKER"),
                  key=lambda o: o.name)


def marker_handles(pose):
    """(vertices, targets) of the markers of `pose`: vertex ids (int32, in marker order) and the
    empties' positions in the pose object's coordinates; a vertex out of range is left out."""
    to_pose = pose.matrix_world.inverted()
    count = len(pose.data.vertices)
    seen, vertices, targets = set(), [], []
    for empty in marker_empties(pose):
        v = empty.sparsedg.marker_vertex
        if 0 <= v < count and v not in seen:
            seen.add(v)
            vertices.append(v)
            targets.append(tuple(to_pose @ empty.matrix_world.translation))
    return np.array(vertices, dtype=np.int32), np.array(targets, dtype=np.float64).reshape(-1, 3)


class MarkerFit:
    """A fit of a pose to its markers: the weights, the offset (the mean of what the fit's pose
    adds to the weights' own pose: its translation, mostly) and the fit's pose."""

    def __init__(self, result, vertices, targets, start=None):
        if start is None:
            fit = result.fit(handles=(vertices, targets))
        else:
            fit = result.fit(handles=(vertices, targets), weights=start)
        self.weights = np.array(fit.weights)
        self.pose = np.array(fit.pose)
        self.alone = result.reconstruct(self.weights)
        self.offset = (self.pose - self.alone).mean(axis=0)
        self.worst_distance = fit.worst_distance

    def keyed_pose(self):
        """What keys of the weights and the offset show."""
        return self.alone + self.offset


def fit_now(pose, start=None):
    """Fits `pose` to its markers here and shows the fit; None when it has no markers (then the
    weights' own pose is shown)."""
    vertices, targets = marker_handles(pose)
    _fitted[pose.as_pointer()] = (vertices, targets)
    if not len(vertices):
        live_pose.show(pose)
        return None
    fit = MarkerFit(live_pose.result_of(pose), vertices, targets, start)
    live_pose.show_fitted(pose, fit.weights, fit.offset, fit.pose)
    return fit


# The targets each pose was last fitted to (or is being fitted to), by pointer.
_fitted = {}
_suspended = 0   # > 0: the handler does nothing (a bake evaluates the empties frame by frame)
_reported = {}


class suspended:
    def __enter__(self):
        global _suspended
        _suspended += 1

    def __exit__(self, *args):
        global _suspended
        _suspended -= 1


def same_handles(a, b):
    return a is not None and b is not None and np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])


def following_poses(scene):
    return [o for o in scene.objects
            if o.type == "MESH" and o.sparsedg.role == "POSE" and o.sparsedg.follow_markers and o.sparsedg.markers]


def report_once(pose, error):
    if _reported.get(pose.as_pointer()) != str(error):
        print("SparseDG: %s: markers: %s" % (pose.name, error))
        _reported[pose.as_pointer()] = str(error)


class LiveFit:
    """The fits of one pose while its markers move: a preview from the weights shown while the
    targets change, the full fit once they have stood still; one fit at a time, on a thread."""

    def __init__(self, pose):
        self.name = pose.name
        self.pointer = pose.as_pointer()
        self.changed_at = time.monotonic()
        self.settled = False      # the full fit of the current targets is shown
        self.thread = None
        self.outcome = None       # (full?, handles, MarkerFit or exception) of the finished fit

    def pose(self):
        obj = bpy.data.objects.get(self.name)
        return obj if obj is not None and obj.as_pointer() == self.pointer else None

    def start(self, pose, handles, full):
        result = live_pose.result_of(pose)
        start = None if full else live_pose.read_weights(pose)

        def run():
            try:
                outcome = MarkerFit(result, handles[0], handles[1], start)
            except Exception as error:  # shown by step(), on Blender's thread
                outcome = error
            self.outcome = (full, handles, outcome)

        _fitted[self.pointer] = handles
        self.thread = threading.Thread(target=run, name="SparseDG marker fit", daemon=True)
        self.thread.start()

    def step(self, now):
        """Shows a finished fit, starts the next; False when nothing more is to be done."""
        pose = self.pose()
        if pose is None or not pose.sparsedg.follow_markers:
            return self.thread is not None and self.thread.is_alive()
        if self.thread is not None:
            if self.thread.is_alive():
                return True
            full, handles, outcome = self.outcome
            self.thread = None
            if isinstance(outcome, Exception):
                report_once(pose, outcome)
                return False
            live_pose.show_fitted(pose, outcome.weights, outcome.offset, outcome.pose)
            self.settled = full
        handles = marker_handles(pose)
        if not same_handles(handles, _fitted.get(self.pointer)):
            self.changed_at, self.settled = now, False
        if not len(handles[0]):
            live_pose.show(pose)
            _fitted[self.pointer] = handles
            return False
        if self.settled:
            return False
        full = now - self.changed_at >= SETTLE_SECONDS
        if full or not same_handles(handles, _fitted.get(self.pointer)):
            self.start(pose, handles, full)
        return True


_live = {}  # pose pointer -> LiveFit


def tick():
    """The timer: steps every live fit; stops itself when none is left."""
    now = time.monotonic()
    for key, live in list(_live.items()):
        try:
            going = live.step(now)
        except (OSError, RuntimeError, ValueError) as error:
            pose = live.pose()
            if pose is not None:
                report_once(pose, error)
            going = False
        if not going:
            del _live[key]
    return POLL_SECONDS if _live else None


def markers_moved(scene):
    """The depsgraph handler's part: a pose whose targets differ from those last fitted gets a
    fit (at once in background mode, else through the timer)."""
    if _suspended:
        return
    for pose in following_poses(scene):
        key = pose.as_pointer()
        handles = marker_handles(pose)
        if key in _live or same_handles(handles, _fitted.get(key)):
            continue
        if bpy.app.background:
            try:
                with suspended():  # the mesh it writes updates the depsgraph again
                    fit_now(pose)
                _reported.pop(key, None)
            except (OSError, RuntimeError, ValueError) as error:
                report_once(pose, error)
            continue
        _live[key] = LiveFit(pose)
        if not bpy.app.timers.is_registered(tick):
            bpy.app.timers.register(tick, first_interval=0.0)


@bpy.app.handlers.persistent
def on_depsgraph_update(scene, depsgraph=None):
    markers_moved(scene)


@bpy.app.handlers.persistent
def on_frame_change(scene, depsgraph=None):
    markers_moved(scene)  # animated empties


def follow_changed(pose):
    """Follow Markers turned on: the markers' fit is shown at the next update, whatever was fitted
    before (the keys may have shown another pose meanwhile)."""
    _fitted.pop(pose.as_pointer(), None)


def forget():
    _fitted.clear()
    _live.clear()
    _reported.clear()


@bpy.app.handlers.persistent
def on_load(*args):
    forget()


def marker_collection(pose, context):
    """The marker collection of `pose`, made on first use inside the pose object's collection."""
    collection = pose.sparsedg.markers
    if collection is None:
        collection = bpy.data.collections.new("%s markers" % pose.name)
        parent = pose.users_collection[0] if pose.users_collection else context.scene.collection
        parent.children.link(collection)
        pose.sparsedg.markers = collection
    return collection


def add_markers(context, pose, vertices):
    """One empty per vertex of `vertices` that has no marker yet, at the vertex as shown; returns
    the empties made."""
    collection = marker_collection(pose, context)
    have = {o.sparsedg.marker_vertex for o in marker_empties(pose)}
    mesh = pose.data
    size = 0.02 * max(max(pose.dimensions), 1e-3) / max(max(pose.scale), 1e-9)
    made = []
    for v in vertices:
        if v in have:
            continue
        empty = bpy.data.objects.new(vertex_marker_name(pose, v), None)
        empty.empty_display_type = "SPHERE"
        empty.empty_display_size = size
        empty.parent = pose  # moves with the pose object; its location is in the pose's coordinates
        empty.location = mesh.vertices[v].co
        empty.sparsedg.role, empty.sparsedg.pose, empty.sparsedg.marker_vertex = "MARKER", pose, v
        collection.objects.link(empty)
        made.append(empty)
    # The markers are where their vertices are: what is shown is their fit already.
    _fitted[pose.as_pointer()] = marker_handles(pose)
    return made


def rig_pose(obj):
    """The pose object of the active object when it is a pose object or one of its markers."""
    if obj is not None and obj.sparsedg.role in ("POSE", "MARKER"):
        return live_pose.pose_object(obj)
    return None


class SPARSEDG_OT_add_markers(bpy.types.Operator):
    bl_idname = "sparsedg.add_markers"
    bl_label = "Add Markers from Selection"
    bl_description = ("One empty per selected vertex of the pose object (Edit Mode selection), at the vertex: "
                      "moving the empties poses the mesh (mesh IK from the components)")
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return rig_pose(context.active_object) is not None

    def execute(self, context):
        pose = rig_pose(context.active_object)
        if pose.mode == "EDIT":
            pose.update_from_editmode()  # the edit-mode selection into the mesh
        selected = [v.index for v in pose.data.vertices if v.select]
        if not selected:
            self.report({"WARNING"}, "select vertices of %s in Edit Mode first" % pose.name)
            return {"CANCELLED"}
        if pose.mode != "OBJECT":
            bpy.ops.object.mode_set(mode="OBJECT")  # the empties are moved in Object Mode
        made = add_markers(context, pose, selected)
        for o in context.view_layer.objects:
            o.select_set(False)
        for empty in made:
            empty.select_set(True)
        if made:
            context.view_layer.objects.active = made[-1]
        self.report({"INFO"}, "%s: %d marker(s) added, %d in all (collection %s)" % (
            pose.name, len(made), len(marker_empties(pose)), pose.sparsedg.markers.name))
        return {"FINISHED"}


CLASSES = [SPARSEDG_OT_add_markers]
HANDLERS = [
    (bpy.app.handlers.depsgraph_update_post, on_depsgraph_update),
    (bpy.app.handlers.frame_change_post, on_frame_change),
    (bpy.app.handlers.load_post, on_load),
]


_register_classes, _unregister_classes = bpy.utils.register_classes_factory(CLASSES)


def register():
    _register_classes()
    live_pose.add_handlers(HANDLERS)


def unregister():
    live_pose.remove_handlers(HANDLERS)
    if bpy.app.timers.is_registered(tick):
        bpy.app.timers.unregister(tick)
    forget()
    _unregister_classes()
