"""bpy.ops.sparsedg.decompose: decomposes a mesh object's animation over the scene's frame range
(frame_sampling.py) with the settings table's keywords as operator properties (components,
method, dmin, ...; settings_properties.py), saves the result file next to the .blend (or in a
temporary folder) and makes the pose object (live_pose.py). The mesh: the object named by
`source`, else the active object, or the source of the active pose object or marker (so that it can
decompose again from a script after the pose object became active). The settings are checked
by sparsedg.check_settings first: bad ones are refused with the module's message, and nothing is
sampled, saved or changed.

From a script (EXEC_DEFAULT) or in background mode it runs to the end before it returns. From
the UI (INVOKE_DEFAULT) it runs on a worker thread with Blender's progress bar and a status line;
Esc cancels, and nothing is saved or changed then."""
import os
import re
import tempfile

import bpy

from . import frame_sampling, live_pose, module_loader, settings_properties
from .decomposition_job import DecompositionJob
from .job_operator import BackgroundJobOperator


_running = []  # the modal decompositions under way (DecompositionJob), oldest first


def running_job():
    """The modal decomposition under way (its stage, step and objective), or None."""
    return _running[0] if _running else None


def result_file_for(obj):
    """Next to the .blend (<blend name>_<object>.sparsedg.h5, as a '//' path), or in the
    temporary folder when the .blend was never saved."""
    name = re.sub(r"[^\w.-]+", "_", obj.name)
    if bpy.data.filepath:
        stem = os.path.splitext(os.path.basename(bpy.data.filepath))[0]
        return "//%s_%s.sparsedg.h5" % (stem, name)
    folder = os.path.join(tempfile.gettempdir(), "sparsedg_blender")
    os.makedirs(folder, exist_ok=True)
    return os.path.join(folder, "%s.sparsedg.h5" % name)


def pose_curve(curve):
    """A curve of the pose's weights or offset: it belongs to one decomposition."""
    return curve.data_path.startswith("sparsedg.weights[") or curve.data_path == live_pose.OFFSET_PATH


def set_aside_pose_curves(pose):
    """The keyed weights and offset of an earlier decomposition would drive other components:
    they leave the pose object's action and are kept, nothing lost, in an action of their own
    ("<pose> weights of an earlier decomposition", with a fake user so that it is saved).
    Returns that action, or None when nothing was keyed."""
    action = pose.animation_data.action if pose.animation_data else None
    if action is None or not any(pose_curve(c) for c in action.fcurves):
        return None
    kept = action.copy()
    kept.name = "%s weights of an earlier decomposition" % pose.name
    kept.use_fake_user = True
    for curve in [c for c in kept.fcurves if not pose_curve(c)]:
        kept.fcurves.remove(curve)
    for curve in [c for c in action.fcurves if pose_curve(c)]:
        action.fcurves.remove(curve)
    return kept


def make_pose_object(context, source, mesh, result, path, numbers):
    """The pose object of `source` (made, or reused from an earlier decomposition) with `mesh`,
    its weights at 0, the source hidden; and the action that keeps the earlier decomposition's
    keyed weights (set_aside_pose_curves), or None."""
    state = source.sparsedg
    pose = state.pose if state.pose and state.pose.sparsedg.role == "POSE" else None
    kept = set_aside_pose_curves(pose) if pose is not None else None
    if pose is None:
        pose = bpy.data.objects.new(source.name + " SparseDG", mesh)
        collection = source.users_collection[0] if source.users_collection else context.scene.collection
        collection.objects.link(pose)
    else:
        old = pose.data
        pose.data = mesh
        if old.users == 0:
            bpy.data.meshes.remove(old)
    pose.matrix_world = source.matrix_world.copy()
    p = pose.sparsedg
    p.role, p.source, p.result_path = "POSE", source, path
    p.frame_start, p.frame_step = numbers[0], (numbers[1] - numbers[0]) if len(numbers) > 1 else 1
    p.components, p.method = result.K, result.method
    p.signed = result.settings["weight_constraint"] == "signed" or bool((result.weights < 0).any())
    state.role, state.pose, state.result_path = "SOURCE", pose, path
    live_pose.make_weight_properties(pose, result.K)
    live_pose.remember(pose, result)
    live_pose.show(pose, force=True)
    source.hide_set(True)
    for o in context.view_layer.objects:
        o.select_set(False)
    pose.select_set(True)
    context.view_layer.objects.active = pose
    return pose, kept


class DecomposeOperatorBase(BackgroundJobOperator):
    """The operator without its settings properties (added from the table in make_operator)."""

    bl_idname = "sparsedg.decompose"
    bl_label = "Decompose Animation"
    bl_description = ("Decompose the active mesh's animation (or the named source's) over the scene's frame range "
                      "into sparse localized deformation components (SparseDG), and pose it with one slider per component")
    bl_options = {"REGISTER", "UNDO"}

    source: bpy.props.StringProperty(
        name="Source", description="the mesh object to decompose, by name (empty: the active object, or the source "
        "of the active pose object)", options={"SKIP_SAVE"})

    @classmethod
    def poll(cls, context):
        # Any context with a scene: the object (by name, active, or the active pose's source) is
        # found and checked in execute, which says what is wrong.
        return context.scene is not None

    def source_object(self, context):
        """The mesh to decompose; ValueError saying why there is none."""
        if self.source:
            obj = bpy.data.objects.get(self.source)
            if obj is None:
                raise ValueError("there is no object '%s'" % self.source)
        else:
            obj = context.active_object
            if obj is not None and obj.sparsedg.role == "MARKER" and live_pose.pose_object(obj) is not None:
                obj = live_pose.pose_object(obj)
            if obj is not None and obj.sparsedg.role == "POSE" and obj.sparsedg.source is not None:
                obj = obj.sparsedg.source
        if obj is None or obj.type != "MESH":
            raise ValueError("select a mesh object or give source='name' (the object is %s)" % (
                "none" if obj is None else "%s, a %s" % (obj.name, obj.type.lower())))
        if obj.sparsedg.role not in ("NONE", "SOURCE"):
            raise ValueError("%s is a SparseDG %s object, not an animation to decompose" % (obj.name, obj.sparsedg.role.lower()))
        return obj

    def settings(self):
        """The keywords for sparsedg.decompose: only the properties that were set."""
        return settings_properties.given_settings(self.properties, self.settings_names)

    def prepare(self, context):
        self.sparsedg = module_loader.import_sparsedg()
        settings = self.settings()
        checked = self.sparsedg.check_settings(**settings)  # ValueError before anything is sampled
        self.source_mesh = self.source_object(context)
        frames, faces, self.numbers, self.mesh = frame_sampling.sample_frames(context, self.source_mesh)
        names = ["frame %d" % n for n in self.numbers]
        try:
            sequence = self.sparsedg.Sequence(frames, faces, names=names, fps=context.scene.render.fps / context.scene.render.fps_base)
        except ValueError:
            bpy.data.meshes.remove(self.mesh)
            raise
        return DecompositionJob(self.sparsedg, sequence, settings, checked["iterations"])

    def finish(self, context, job):
        if job.error is not None:
            bpy.data.meshes.remove(self.mesh)
            if job.cancelled:
                self.report({"WARNING"}, "SparseDG: cancelled; nothing was saved")
                return {"CANCELLED"}
            self.report({"ERROR"}, "SparseDG: %s" % job.error)
            return {"CANCELLED"}
        result = job.result
        path = result_file_for(self.source_mesh)
        try:
            result.save(bpy.path.abspath(path))
        except OSError as error:
            bpy.data.meshes.remove(self.mesh)
            self.report({"ERROR"}, "SparseDG: %s" % error)
            return {"CANCELLED"}
        pose, kept = make_pose_object(context, self.source_mesh, self.mesh, result, path, self.numbers)
        self.report({"INFO"}, "SparseDG: %s, K = %d, %d iterations, objective %.6f; saved %s; pose: %s%s" % (
            result.method, result.K, len(result.objectives), result.objectives[-1], bpy.path.abspath(path), pose.name,
            "; the earlier keyed weights are kept in the action '%s'" % kept.name if kept else ""))
        return {"FINISHED"}

    # BackgroundJobOperator's hooks: the progress in thousandths, the stage and objective.
    prepare_errors = (ImportError, ValueError, frame_sampling.SamplingError)

    def progress_total(self):
        return 1000

    def progress(self, job):
        return int(1000 * job.fraction())

    def status_text(self, job):
        text = "SparseDG: %s %d" % (job.stage, job.step)
        if job.stage == "iteration":
            text += ", objective %.3f" % job.objective
        return text

    def started(self, job):
        _running.append(job)

    def ended(self, job):
        _running.remove(job)


def make_operator(sparsedg):
    """The operator class with one property per keyword of the settings table."""
    props = settings_properties.settings_properties(sparsedg, hard_limits=False)
    return type("SPARSEDG_OT_decompose", (DecomposeOperatorBase, bpy.types.Operator), {
        "__annotations__": {**DecomposeOperatorBase.__annotations__, **props},
        "settings_names": list(props),
    })


class SPARSEDG_OT_decompose_unavailable(bpy.types.Operator):
    """Stands in for the operator when the module cannot be imported: says why."""

    bl_idname = "sparsedg.decompose"
    bl_label = "Decompose Animation"
    bl_description = "SparseDG's Python module is missing"
    components: bpy.props.IntProperty(default=50)

    def execute(self, context):
        try:
            module_loader.import_sparsedg()
        except ImportError as error:
            self.report({"ERROR"}, str(error))
        return {"CANCELLED"}


_registered = []


def register():
    try:
        cls = make_operator(module_loader.import_sparsedg())
    except ImportError as error:
        print("SparseDG:", error)
        cls = SPARSEDG_OT_decompose_unavailable
    bpy.utils.register_class(cls)
    _registered.append(cls)


def unregister():
    while _registered:
        bpy.utils.unregister_class(_registered.pop())
