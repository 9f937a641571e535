# The Blender add-on (app/blender/sparsedg_blender), headless, on the skinned FBX that
# make_animations.py makes (the CTest fixture blender_animations):
#
#   blender -b --factory-startup --python-exit-code 1 --python test_blender_addon.py -- \
#       ADDON.zip SKIN.fbx SPARSEDG_CLI OUTPUT_FOLDER
#
# with BLENDER_USER_SCRIPTS and BLENDER_USER_CONFIG set to scratch folders (the add-on is
# installed there, as Preferences > Add-ons > Install... does, not into the user's Blender).
# Checks: the add-on installs and finds the module bundled next to it; bpy.ops.sparsedg.decompose
# (components=4) saves a result next to the .blend; the input is Blender's evaluated mesh; with
# weight 1 on one component the pose object's evaluated mesh equals `sparsedg reconstruct
# --weights k=1` of that result (object space) to 1e-4 of the diagonal; the buttons (reset, weights
# from a frame, bake pose, bake components); a weight set from a script updates the mesh at once;
# set_weights changes nothing when one value is bad; a keyed slider animates the mesh; the
# worker-thread job of the modal operator runs and cancels; bad settings are refused with the
# Python module's message and change nothing; a second decompose with the pose object active;
# the python blocks of docs/blender.md run (the second: markers, baked); the panel shows every setting of the table; an
# earlier add-on's custom-property weights are adopted on load.
import math
import os
import re
import types
import shutil
import subprocess
import sys
import time

import numpy as np

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_checks import RecordingLayout, check, diagonal, finish, mesh_positions  # noqa: E402

addon_zip, fbx, cli, out = sys.argv[sys.argv.index("--") + 1:][:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)


def cli_pose(result_file, weights, name):
    obj = os.path.join(out, name + ".obj")
    text = ",".join("%d=%r" % kw for kw in weights.items())
    subprocess.run([cli, "reconstruct", result_file, "-o", obj, "--weights", text], check=True, capture_output=True)
    with open(obj) as f:
        return np.array([[float(v) for v in line.split()[1:4]] for line in f if line.startswith("v ")])


bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_install(filepath=addon_zip, overwrite=True)
bpy.ops.preferences.addon_enable(module="sparsedg_blender")
import sparsedg_blender  # noqa: E402
import sparsedg  # noqa: E402

addons = bpy.utils.user_resource("SCRIPTS", path="addons")
check(sparsedg_blender.__file__.startswith(addons), "the add-on is installed in %s" % addons)
check(sparsedg.__file__.startswith(os.path.join(addons, "sparsedg_blender")),
      "the add-on found the module bundled next to it: %s" % sparsedg.__file__)

bpy.ops.import_scene.fbx(filepath=fbx)
scene = bpy.context.scene
rig = next(o for o in scene.objects if o.type == "ARMATURE")
tube = next(o for o in scene.objects if o.type == "MESH")
scene.frame_start, scene.frame_end = map(int, rig.animation_data.action.frame_range)
bpy.context.view_layer.objects.active = tube
tube.select_set(True)
bpy.ops.wm.save_as_mainfile(filepath=os.path.join(out, "scene.blend"))

start = time.monotonic()
done = bpy.ops.sparsedg.decompose(components=4)
print("decompose: %s in %.2f s" % (done, time.monotonic() - start))
check(done == {"FINISHED"}, "bpy.ops.sparsedg.decompose(components=4) finished")
path = sparsedg_blender.result_path(tube)
check(path == os.path.join(out, "scene_Tube.sparsedg.h5") and os.path.exists(path), "the result is next to the .blend: %s" % path)
result = sparsedg.load_result(path)
pose = tube.sparsedg.pose
check(result.K == 4 and len(result.frame_names) == scene.frame_end - scene.frame_start + 1,
      "the result: K = %d, %d frames (the scene's range)" % (result.K, len(result.frame_names)))
check(pose is not None and sparsedg_blender.result_path(pose) == path and bpy.context.active_object == pose,
      "the pose object %s is active" % (pose and pose.name))

# The input was Blender's evaluated mesh in object space: frame 0 as decomposed is the tube at the first frame.
scene.frame_set(scene.frame_start)
first = mesh_positions(tube)
d = diagonal(first)
difference = np.abs(result.reference - first).max() / d
check(difference <= 1e-6, "the decomposed frame 0 is the evaluated tube at frame %d (%.2g of the diagonal)" % (scene.frame_start, difference))

# Weight 1 on one component: the pose object's mesh is the CLI's reconstruction.
moves = [np.abs(result.reconstruct({k: 1.0}) - result.reconstruct()).max() for k in range(result.K)]
k = int(np.argmax(moves))
sparsedg_blender.set_weights(tube, {k: 1.0})
expected = cli_pose(path, {k: 1.0}, "component%d" % k)
difference = np.abs(mesh_positions(pose) - expected).max() / diagonal(expected)
print("component %d at weight 1 moves a vertex by %.3g of the diagonal" % (k, moves[k] / d))
check(moves[k] > 0.01 * d, "component %d moves the mesh" % k)
check(difference <= 1e-4, "weight 1 on component %d: the evaluated pose equals `sparsedg reconstruct --weights %d=1` "
      "to %.2g of the diagonal" % (k, k, difference))

# The buttons.
done = bpy.ops.sparsedg.reset_weights()
rest = cli_pose(path, {0: 0.0}, "rest")
check(done == {"FINISHED"} and np.abs(mesh_positions(pose) - rest).max() <= 1e-4 * d, "Reset: the rest pose")
scene.frame_set(scene.frame_start + 7)
done = bpy.ops.sparsedg.weights_from_frame()
expected = cli_pose(path, {j: w for j, w in enumerate(result.weights[7])}, "frame7")
check(done == {"FINISHED"} and np.allclose(sparsedg_blender.live_pose.read_weights(pose), result.weights[7])
      and np.abs(mesh_positions(pose) - expected).max() <= 1e-4 * d, "From Current Frame: frame 7's weights and pose")
done = bpy.ops.sparsedg.bake_pose()
shapes = pose.sparsedg.shapes
keys = shapes.data.shape_keys.key_blocks if shapes else []
baked = np.empty(3 * len(pose.data.vertices), dtype=np.float32)
if "pose 001" in keys:
    keys["pose 001"].data.foreach_get("co", baked)
check(done == {"FINISHED"} and "pose 001" in keys and np.abs(baked.reshape(-1, 3) - expected).max() <= 1e-4 * d,
      "Bake Pose as Shape Key: 'pose 001' holds the pose")
done = bpy.ops.sparsedg.bake_components()
blend = result.blend_shapes()
keys = shapes.data.shape_keys.key_blocks
names = [key.name for key in keys]
check(done == {"FINISHED"} and all(n in names for n in blend.names) and names[0] == "Basis",
      "Bake Components as Shape Keys: %s" % ", ".join(names))
keys[blend.names[k]].data.foreach_get("co", baked)
alone = cli_pose(path, {k: 1.0}, "component%d" % k)
check(np.abs(baked.reshape(-1, 3) - alone).max() <= 1e-4 * d, "the shape key %s is component %d at weight 1" % (blend.names[k], k))

# A weight set from a script (no frame change, no update_tag): the mesh follows at once.
sparsedg_blender.set_weights(pose, [0.0] * result.K)
pose.sparsedg.weights[k].value = 1.0
check(np.abs(mesh_positions(pose) - alone).max() <= 1e-4 * d,
      "pose.sparsedg.weights[%d].value = 1: the mesh is component %d's at once" % (k, k))
pose.sparsedg.weights[k].value = 0.0
check(np.abs(mesh_positions(pose) - rest).max() <= 1e-4 * d, "and back to 0: the rest pose")

# set_weights checks every value before it changes one.
sparsedg_blender.set_weights(pose, {k: 0.25})
before, shown = sparsedg_blender.live_pose.read_weights(pose), mesh_positions(pose)
for bad in ({(k + 1) % result.K: 0.3, k: math.nan}, {k: 0.5, result.K: 1.0}, {k: 0.5, "1": 1.0},
            {k: 0.5, 0 if k else 1: "heavy"}, [0.5] * (result.K + 1), {k: math.inf}):
    try:
        sparsedg_blender.set_weights(pose, bad)
        refused = ""
    except ValueError as error:
        refused = str(error)
    check(refused and np.array_equal(sparsedg_blender.live_pose.read_weights(pose), before)
          and np.array_equal(mesh_positions(pose), shown),
          "set_weights(pose, %r) refused (%s), no weight and not the mesh changed" % (bad, refused))

# A keyed slider animates the pose.
sparsedg_blender.set_weights(pose, [0.0] * result.K)
name = sparsedg_blender.weight_path(k)
scene.frame_set(2)
pose.keyframe_insert(name, frame=2)
pose.sparsedg.weights[k].value = 1.0
pose.keyframe_insert(name, frame=12)
scene.frame_set(12)
at12 = mesh_positions(pose)
scene.frame_set(7)
at7 = mesh_positions(pose)
w7 = pose.sparsedg.weights[k].value
half = result.reconstruct({k: w7})
scene.frame_set(2)
at2 = mesh_positions(pose)
check(np.abs(at12 - alone).max() <= 1e-4 * d, "keyed: at frame 12 (weight 1) the pose is component %d's" % k)
check(np.abs(at2 - rest).max() <= 1e-4 * d, "keyed: at frame 2 (weight 0) the rest pose")
check(0 < w7 < 1 and 0.01 * d < np.abs(at7 - rest).max() and np.abs(at7 - half).max() <= 1e-4 * d,
      "keyed: at frame 7 the pose of the interpolated weight %.3f" % w7)
pose.animation_data_clear()

# The modal operator's worker thread: runs to the end, and cancels.
frames, faces, numbers, first_mesh = sparsedg_blender.frame_sampling.sample_frames(bpy.context, tube)
bpy.data.meshes.remove(first_mesh)
sequence = sparsedg.Sequence(frames, faces)
job = sparsedg_blender.decomposition_job.DecompositionJob(sparsedg, sequence, {"components": 4}, 100)
job.start()
job.wait(120)
check(job.done and job.error is None and np.allclose(job.result.weights, result.weights, atol=1e-9),
      "the worker thread's decomposition is the operator's (stage %s)" % job.stage)
job = sparsedg_blender.decomposition_job.DecompositionJob(sparsedg, sequence, {"components": 4, "tolerance": 0, "iterations": 100000}, 100000)
job.start()
while job.stage != "iteration" and not job.done:
    time.sleep(0.01)
job.cancel()
job.wait(60)
check(job.done and job.cancelled, "Esc's cancel stops the worker thread (at iteration %d)" % job.step)

# The modal loop both long operators share (job_operator.py), driven as Blender's window manager
# would: a timer updates the progress and the status, Esc cancels, the end tidies up and finishes.
class FakeJob:
    def __init__(self):
        self.done, self.cancels, self.steps = False, 0, 3

    def cancel(self):
        self.cancels += 1


class FakeWindowManager:
    def __init__(self):
        self.calls = []

    def progress_update(self, value):
        self.calls.append(("progress", value))

    def event_timer_remove(self, timer):
        self.calls.append(("timer removed", timer))

    def progress_end(self):
        self.calls.append(("progress end",))


class CountingOperator(sparsedg_blender.job_operator.BackgroundJobOperator):
    def progress(self, job):
        return job.steps

    def status_text(self, job):
        return "SparseDG: step %d" % job.steps

    def ended(self, job):
        self.ended_with = job

    def finish(self, context, job):
        return {"FINISHED"} if not job.cancels else {"CANCELLED"}


statuses = []
fake = types.SimpleNamespace(window_manager=FakeWindowManager(),
                             workspace=types.SimpleNamespace(status_text_set=statuses.append))
op = CountingOperator()
op.job, op.timer = FakeJob(), "the timer"
running = op.modal(fake, types.SimpleNamespace(type="TIMER", value="NOTHING"))
check(running == {"PASS_THROUGH"} and fake.window_manager.calls == [("progress", 3)]
      and statuses == ["SparseDG: step 3 (Esc to cancel)"],
      "the modal loop: a timer tick shows the progress and the status while the job runs (%s, %s)" % (
          fake.window_manager.calls, statuses))
op.modal(fake, types.SimpleNamespace(type="ESC", value="PRESS"))
check(op.job.cancels == 1, "the modal loop: Esc cancels the job")
op.job.done = True
ended = op.modal(fake, types.SimpleNamespace(type="TIMER", value="NOTHING"))
check(ended == {"CANCELLED"} and op.ended_with is op.job and fake.window_manager.calls[-2:] == [
      ("timer removed", "the timer"), ("progress end",)] and statuses[-1] is None,
      "the modal loop: at the end the timer, progress and status are cleared and finish() answers (%s)" % ended)

# Bad settings: refused with the Python module's message (sparsedg.decompose's, from the one
# settings table), nothing sampled, saved or changed.
with open(path, "rb") as f:
    saved = f.read()
objects, meshes, active = len(bpy.data.objects), len(bpy.data.meshes), bpy.context.view_layer.objects.active
for bad in ({"components": 0}, {"dmin": 0.8, "dmax": 0.7}, {"dmin": 0.5, "dmax": 0.5}, {"iterations": 0},
            {"lambda_": -1.0}, {"sliver_guard": 2.0}, {"compat": True, "component_solver": "fast"}):
    try:
        sparsedg.decompose(sequence, **bad)
        python = "(Python decomposed)"
    except ValueError as error:
        python = str(error)
    try:
        done = bpy.ops.sparsedg.decompose(**bad)
        said = "(it returned %s)" % done
    except RuntimeError as error:  # an operator's ERROR report, as a script sees it
        said = str(error)
    with open(path, "rb") as f:
        same_file = f.read() == saved
    check(("SparseDG: " + python) in said and same_file and len(bpy.data.objects) == objects
          and len(bpy.data.meshes) == meshes and bpy.context.view_layer.objects.active == active
          and pose.sparsedg.components == result.K,
          "decompose(%s) refused as Python refuses it (%s) and changed nothing" % (
              ", ".join("%s=%r" % kv for kv in bad.items()), python))

# A second decompose from a script with the pose object active (its source is decomposed again).
check(bpy.context.view_layer.objects.active == pose, "the pose object is active")
done = bpy.ops.sparsedg.decompose(components=3)
check(done == {"FINISHED"} and tube.sparsedg.pose == pose and pose.sparsedg.components == 3
      and len(pose.sparsedg.weights) == 3 and sparsedg.load_result(path).K == 3,
      "a second decompose with the pose active: K = 3 on the same pose object %s" % pose.name)

# The python block of docs/blender.md, as it stands.
docs = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "blender.md")
with open(docs) as f:
    blocks = re.findall(r"```python\n(.*?)```", f.read(), re.S)
check(len(blocks) == 2, "docs/blender.md has two python blocks (scripts, markers)")
namespace = {}
exec(compile(blocks[0], "docs/blender.md", "exec"), namespace)
result = sparsedg.load_result(path)
weights = np.array([0.0, 1.0, 0.5, -0.5])
curve = pose.animation_data.action.fcurves.find(sparsedg_blender.weight_path(1)) if pose.animation_data else None
check(namespace["pose"] == pose and namespace["path"] == path and result.K == 4 and result.settings["dmax"] == 0.45,
      "docs/blender.md: decomposed again on the same pose object, K = 4, dmax = %r" % result.settings["dmax"])
check(np.allclose(sparsedg_blender.live_pose.read_weights(pose), weights)
      and np.abs(mesh_positions(pose) - result.reconstruct(weights)).max() <= 1e-4 * d,
      "docs/blender.md: the weights set and the mesh their pose")
check(curve is not None and len(curve.keyframe_points) == 1, "docs/blender.md: the weight keyed")

# Its second block, the markers: three empties, the fit of frames 1-10 keyed, playback the keys.
exec(compile(blocks[1], "docs/blender.md (markers)", "exec"), namespace)
markers = sparsedg_blender.marker_rig.marker_empties(pose)
check(sorted(m.sparsedg.marker_vertex for m in markers) == [0, 100, 193], "docs/blender.md: markers on vertices %s"
      % sorted(m.sparsedg.marker_vertex for m in markers))
paths = [(sparsedg_blender.weight_path(j), 0) for j in range(result.K)] + [("sparsedg.offset", i) for i in range(3)]
keyed = [sorted(int(round(p.co[0])) for p in pose.animation_data.action.fcurves.find(path, index=i).keyframe_points)
         for path, i in paths]
check(all(frames == list(range(1, 11)) for frames in keyed) and not pose.sparsedg.follow_markers,
      "docs/blender.md: every weight and the offset keyed at frames 1-10, Follow Markers off")
scene.frame_set(10)
vertices, targets = sparsedg_blender.marker_rig.marker_handles(pose)
fit = sparsedg_blender.marker_rig.MarkerFit(result, vertices, targets)
check(np.abs(mesh_positions(pose) - fit.keyed_pose()).max() <= 1e-4 * d,
      "docs/blender.md: at frame 10 the keyed fit of the empties there")

# The panel (drawn into a layout that records what it is given: background mode draws no panel):
# the settings table's every row, the method and K on top and the others under Advanced; its
# Decompose Again button names the active pose object's source and passes the settings changed.
table = [sparsedg_blender.settings_properties.property_name(row) for row in sparsedg.settings_table()]
settings = scene.sparsedg
settings.property_unset("show_advanced")
layout = RecordingLayout()
sparsedg_blender.panel.VIEW3D_PT_sparsedg.draw(types.SimpleNamespace(layout=layout), bpy.context)
closed = [name for data, name in layout.props if data == settings]
settings.show_advanced = True
settings.dmax = 0.45
layout = RecordingLayout()
sparsedg_blender.panel.VIEW3D_PT_sparsedg.draw(types.SimpleNamespace(layout=layout), bpy.context)
shown = [name for data, name in layout.props if data == settings and name != "show_advanced"]
check(closed == ["method", "components", "show_advanced"], "the panel, Advanced closed: %s" % ", ".join(closed))
check(sorted(shown) == sorted(table) and len(shown) == len(table),
      "the panel, Advanced open: every setting of the table (%d)" % len(table))
# Under Advanced a field's label stands on a line of its own (beside it the default sidebar cuts it).
advanced = [n for n in shown if n not in ("method", "components")
            and settings.bl_rna.properties[n].type != "BOOLEAN"]
check(advanced and all(layout.texts[n] == "" and settings.bl_rna.properties[n].name in layout.labels for n in advanced),
      "the panel, Advanced open: each field's label on its own line (%d fields)" % len(advanced))
decompose = [(text, vars(op)) for idname, text, op in layout.ops if idname == "sparsedg.decompose"]
check(decompose == [("Decompose Again", {"source": tube.name, "dmax": 0.45})],
      "the pose object's panel: %s" % decompose)
sliders = [data for data, name in layout.props if name == "value"]
check(sliders == list(pose.sparsedg.weights), "the panel: one slider per weight (%d)" % len(sliders))
done = bpy.ops.sparsedg.reset_settings()
defaults = {row["keyword"]: row["default"] for row in sparsedg.settings_table()}
check(done == {"FINISHED"} and not any(settings.is_property_set(name) for name in table)
      and abs(settings.dmax - defaults["dmax"]) < 1e-6, "the panel's Defaults: no setting given, d_max %.4f" % settings.dmax)

# A pose object of the earlier add-on (weights as custom properties component_00, ..., one keyed)
# takes them as its weights when a .blend is loaded.
pose.animation_data_clear()
pose.sparsedg.weights.clear()
old = [0.25, -0.5, 0.0, 1.0]
for j, w in enumerate(old):
    pose["component_%02d" % j] = w
pose.keyframe_insert('["component_01"]', frame=3)
sparsedg_blender.live_pose.on_load()
curve = pose.animation_data.action.fcurves[0]
check(np.array_equal(sparsedg_blender.live_pose.read_weights(pose), old) and "component_00" not in pose.keys()
      and curve.data_path == sparsedg_blender.weight_path(1) and len(pose.animation_data.action.fcurves) == 1,
      "an earlier add-on's custom properties became the weights, the keyed one's curve with them")

finish("test_blender_addon")
