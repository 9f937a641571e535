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
# from a frame, bake pose, bake components); a keyed slider animates the mesh; the worker-thread
# job of the modal operator runs and cancels.
import os
import shutil
import subprocess
import sys
import time

import numpy as np

import bpy

addon_zip, fbx, cli, out = sys.argv[sys.argv.index("--") + 1:][:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
failures = []


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + message, flush=True)
    if not condition:
        failures.append(message)


def diagonal(x):
    return float(np.linalg.norm(x.max(axis=0) - x.min(axis=0)))


def mesh_positions(obj):
    """The evaluated mesh of `obj`, object space, float64."""
    evaluated = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    mesh = evaluated.to_mesh()
    co = np.empty(3 * len(mesh.vertices), dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    evaluated.to_mesh_clear()
    return co.reshape(-1, 3).astype(np.float64)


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

# A keyed slider animates the pose.
sparsedg_blender.set_weights(pose, [0.0] * result.K)
name = '["component_%02d"]' % k
scene.frame_set(2)
pose.keyframe_insert(name, frame=2)
pose[name[2:-2]] = 1.0
pose.keyframe_insert(name, frame=12)
scene.frame_set(12)
at12 = mesh_positions(pose)
scene.frame_set(7)
at7 = mesh_positions(pose)
w7 = float(pose[name[2:-2]])
half = result.reconstruct({k: w7})
scene.frame_set(2)
at2 = mesh_positions(pose)
check(np.abs(at12 - alone).max() <= 1e-4 * d, "keyed: at frame 12 (weight 1) the pose is component %d's" % k)
check(np.abs(at2 - rest).max() <= 1e-4 * d, "keyed: at frame 2 (weight 0) the rest pose")
check(0 < w7 < 1 and 0.01 * d < np.abs(at7 - rest).max() and np.abs(at7 - half).max() <= 1e-4 * d,
      "keyed: at frame 7 the pose of the interpolated weight %.3f" % w7)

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

print("test_blender_addon: %d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
