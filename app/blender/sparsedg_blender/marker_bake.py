"""Bake Marker Pose: the marker fit of every frame of a range as keys of the pose object's weights
and offset, so that playback shows the posed mesh without the marker handler.

Per frame the empties are evaluated (they may be animated), the pose is fitted to them (the full
fit, marker_rig.MarkerFit) and its weights and offset are keyed. Keys hold the weights' pose
moved by the offset, not what mesh IK's carry adds beyond a translation: the bake reports how far
that is from the fit (rms and worst vertex over the diagonal, the worst frame), and
docs/blender.md, "Posing with empties", has it measured.

From the interface the fits run on a worker thread with Blender's progress indicator, and Esc
cancels: then no key is written (the keys are written at the end, all at once). From a script
or in background mode it runs to the end before it returns."""
import threading

import numpy as np

import bpy

from . import live_pose, marker_rig
from .job_operator import BackgroundJobOperator


def diagonal(x):
    return float(np.linalg.norm(x.max(axis=0) - x.min(axis=0)))


def frame_targets(scene, pose, frames):
    """The markers' (vertices, targets) at each frame (the scene is set to each), the current
    frame restored."""
    current = scene.frame_current, scene.frame_subframe
    handles = []
    with marker_rig.suspended():
        for f in frames:
            scene.frame_set(f)
            handles.append(marker_rig.marker_handles(pose))
        scene.frame_set(current[0], subframe=current[1])
    return handles


class BakeJob:
    """The fits of a bake, one frame after the other, on the caller's thread (run) or a worker
    (start); cancel() stops before the next frame."""

    def __init__(self, result, handles):
        self.result, self.handles = result, handles
        self.fits = []
        self.error = None
        self._cancel = threading.Event()
        self._thread = None
        self.scale = diagonal(result.reference)

    def run(self):
        try:
            for vertices, targets in self.handles:
                if self._cancel.is_set():
                    return
                self.fits.append(marker_rig.MarkerFit(self.result, vertices, targets))
        except Exception as error:  # reported on Blender's thread
            self.error = error

    def start(self):
        self._thread = threading.Thread(target=self.run, name="SparseDG marker bake", daemon=True)
        self._thread.start()

    def cancel(self):
        self._cancel.set()

    @property
    def cancelled(self):
        return self._cancel.is_set()

    @property
    def done(self):
        return self._thread is None or not self._thread.is_alive()

    def misfit(self):
        """What the keys leave of the fits: (rms, worst, frame index of the worst) over the
        diagonal, the keyed pose (weights and offset) against the fit's pose."""
        worst, rms, at = 0.0, 0.0, 0
        for i, fit in enumerate(self.fits):
            distance = np.linalg.norm(fit.keyed_pose() - fit.pose, axis=1) / self.scale
            rms = max(rms, float(np.sqrt(np.mean(distance ** 2))))
            if distance.max() > worst:
                worst, at = float(distance.max()), i
        return rms, worst, at


def fcurve(action, path, index):
    curve = action.fcurves.find(path, index=index)
    return curve if curve is not None else action.fcurves.new(path, index=index, action_group="SparseDG")


def write_keys(pose, frames, fits):
    """One key per frame on each weight and each offset coordinate (replacing keys there)."""
    if pose.animation_data is None:
        pose.animation_data_create()
    if pose.animation_data.action is None:
        pose.animation_data.action = bpy.data.actions.new("%s pose" % pose.name)
    action = pose.animation_data.action
    channels = [(live_pose.weight_path(k), 0, [fit.weights[k] for fit in fits]) for k in range(pose.sparsedg.components)]
    channels += [(live_pose.OFFSET_PATH, i, [fit.offset[i] for fit in fits]) for i in range(3)]
    for path, index, values in channels:
        curve = fcurve(action, path, index)
        for f, value in zip(frames, values):
            curve.keyframe_points.insert(f, float(value), options={"FAST"})
        curve.update()


class SPARSEDG_OT_bake_markers(BackgroundJobOperator, bpy.types.Operator):
    bl_idname = "sparsedg.bake_markers"
    bl_label = "Bake Marker Pose"
    bl_description = ("For each frame of the range, the pose fitted to the marker empties (they may be animated) "
                      "as keys of the weights and the offset: playback shows it without following the markers")
    bl_options = {"REGISTER", "UNDO"}

    use_scene_range: bpy.props.BoolProperty(name="Scene's Frame Range", default=True,
                                            description="bake the scene's frame range (else frame_start..frame_end)")
    frame_start: bpy.props.IntProperty(name="Start", default=1)
    frame_end: bpy.props.IntProperty(name="End", default=250)

    @classmethod
    def poll(cls, context):
        pose = live_pose.pose_object(context.active_object)
        return pose is not None and bool(marker_rig.marker_empties(pose))

    def frames(self, context):
        scene = context.scene
        first, last = (scene.frame_start, scene.frame_end) if self.use_scene_range else (self.frame_start, self.frame_end)
        return list(range(first, last + 1, scene.frame_step if self.use_scene_range else 1))

    def prepare(self, context):
        self.pose = live_pose.pose_object(context.active_object)
        self.frame_numbers = self.frames(context)
        if not self.frame_numbers:
            raise ValueError("the frame range is empty")
        handles = frame_targets(context.scene, self.pose, self.frame_numbers)
        empty = [f for f, (vertices, _) in zip(self.frame_numbers, handles) if not len(vertices)]
        if empty:
            raise ValueError("%s has no markers at frame %d" % (self.pose.name, empty[0]))
        return BakeJob(live_pose.result_of(self.pose), handles)

    def finish(self, context, job):
        if job.cancelled:
            self.report({"WARNING"}, "SparseDG: bake cancelled; no key was written")
            return {"CANCELLED"}
        if job.error is not None:
            self.report({"ERROR"}, "SparseDG: %s" % job.error)
            return {"CANCELLED"}
        pose = self.pose
        write_keys(pose, self.frame_numbers, job.fits)
        pose.sparsedg.follow_markers = False  # the keys play now, not the markers
        live_pose.show(pose, force=True)
        rms, worst, at = job.misfit()
        self.report({"INFO"}, "SparseDG: %s: %d frames keyed (%d-%d); the keys leave up to %.3f%% rms of the "
                    "diagonal from the fit, worst vertex %.3f%% at frame %d; Follow Markers is off" % (
                        pose.name, len(job.fits), self.frame_numbers[0], self.frame_numbers[-1], 100 * rms,
                        100 * worst, self.frame_numbers[at]))
        return {"FINISHED"}

    # BackgroundJobOperator's hooks: one step a frame.
    prepare_errors = (OSError, RuntimeError, ValueError)
    timer_seconds = 0.1

    def progress_total(self):
        return len(self.frame_numbers)

    def progress(self, job):
        return len(job.fits)

    def status_text(self, job):
        return "SparseDG: baking %s, frame %d of %d" % (self.pose.name, len(job.fits) + 1, len(self.frame_numbers))


CLASSES = [SPARSEDG_OT_bake_markers]


# Blender's own pair: registers in order, unregisters in reverse.
register, unregister = bpy.utils.register_classes_factory(CLASSES)
