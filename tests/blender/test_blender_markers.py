# The add-on's posing rig of empties (app/blender/sparsedg_blender/marker_rig.py, marker_bake.py),
# headless, on the skinned FBX tube that make_animations.py makes (the fixture blender_animations):
#
#   blender -b --factory-startup --python-exit-code 1 --python test_blender_markers.py -- \
#       ADDON.zip SKIN.fbx OUTPUT_FOLDER
#
# with BLENDER_USER_SCRIPTS and BLENDER_USER_CONFIG set to scratch folders, as for
# test_blender_addon.py. Checks: Add Markers from Selection makes one empty per selected vertex
# (Edit Mode selection) with its vertex id, at the vertex, in the pose's marker collection; the
# empties set where a decomposed frame has those vertices, a depsgraph update fits the pose to them
# (mesh IK, Result.fit(handles=...)): each marker vertex on its empty, the other vertices towards
# that frame, the mesh, weights and offset those of the module's fit; a removed empty is no
# longer a marker; the interactive path (LiveFit: a preview from the weights shown, the full fit
# once the targets stand still) ends on the full fit; Bake Marker Pose over animated empties keys
# every weight and the offset once per frame, turns Follow Markers off, and playback (the marker
# handlers removed) shows the keyed fit at each baked frame; a cancelled bake job fits nothing;
# Decompose Again sets the earlier keyed weights aside (off the pose, kept in an action of their
# own); the panel shows the rig's buttons and puts the Advanced section's labels above their fields.
import os
import shutil
import sys
import types

import bmesh
import numpy as np
from mathutils import Matrix, Vector

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_checks import RecordingLayout, check, diagonal, finish, mesh_positions  # noqa: E402

addon_zip, fbx, out = sys.argv[sys.argv.index("--") + 1:][:3]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)


def farthest_points(x, n):
    chosen = [0]
    distance = np.linalg.norm(x - x[0], axis=1)
    while len(chosen) < n:
        chosen.append(int(np.argmax(distance)))
        distance = np.minimum(distance, np.linalg.norm(x - x[chosen[-1]], axis=1))
    return chosen


def rms(a, b):
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=1))))


bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_install(filepath=addon_zip, overwrite=True)
bpy.ops.preferences.addon_enable(module="sparsedg_blender")
import sparsedg_blender  # noqa: E402
from sparsedg_blender import live_pose, marker_bake, marker_rig  # noqa: E402

bpy.ops.import_scene.fbx(filepath=fbx)
scene = bpy.context.scene
rig = next(o for o in scene.objects if o.type == "ARMATURE")
tube = next(o for o in scene.objects if o.type == "MESH")
scene.frame_start, scene.frame_end = map(int, rig.animation_data.action.frame_range)
bpy.context.view_layer.objects.active = tube
tube.select_set(True)
bpy.ops.wm.save_as_mainfile(filepath=os.path.join(out, "scene.blend"))
check(bpy.ops.sparsedg.decompose(components=4) == {"FINISHED"}, "decompose(components=4)")
pose = tube.sparsedg.pose
result = live_pose.result_of(pose)
reference = result.reference
d = diagonal(reference)
print("the pose object's transform: %s" % [list(map(lambda v: round(v, 4), row)) for row in pose.matrix_world])

# 1. Add Markers from Selection: the Edit Mode selection of 4 vertices.
chosen = farthest_points(reference, 4)
bpy.context.view_layer.objects.active = pose
bpy.ops.object.mode_set(mode="EDIT")
edit = bmesh.from_edit_mesh(pose.data)
for v in edit.verts:
    v.select_set(v.index in chosen)
bmesh.update_edit_mesh(pose.data)
done = bpy.ops.sparsedg.add_markers()
empties = marker_rig.marker_empties(pose)
collection = pose.sparsedg.markers
shown = mesh_positions(pose)
check(done == {"FINISHED"} and pose.mode == "OBJECT", "Add Markers from Selection finished, back in Object Mode")
check(sorted(e.sparsedg.marker_vertex for e in empties) == sorted(chosen) and len(empties) == len(chosen),
      "one empty per selected vertex, with its vertex id: %s" % sorted(e.sparsedg.marker_vertex for e in empties))
check(all(e.type == "EMPTY" and e.name == "%s vertex %d" % (pose.name, e.sparsedg.marker_vertex) for e in empties),
      "each empty is named after its vertex: %s" % ", ".join(e.name for e in empties))
check(collection is not None and collection.name == "%s markers" % pose.name
      and all(e.name in collection.objects for e in empties), "the empties are in the collection %s"
      % (collection and collection.name))
at_vertex = max(float(np.linalg.norm(np.array(pose.matrix_world.inverted() @ e.matrix_world.translation)
                                     - shown[e.sparsedg.marker_vertex])) for e in empties)
check(at_vertex <= 1e-6 * d, "each empty is at its vertex (%.2g of the diagonal)" % at_vertex)
done = bpy.ops.sparsedg.add_markers()
check(len(marker_rig.marker_empties(pose)) == len(chosen), "adding the same vertices again adds no second marker")

# 2. The empties moved to where decomposed frame 12 has their vertices (the pose object's
# coordinates, the reference placement): one by its world matrix, the others by their location.
frame = 12
planted = result.reproduce_frame(frame)
by_vertex = {e.sparsedg.marker_vertex: e for e in empties}
vertices = np.array([e.sparsedg.marker_vertex for e in empties], dtype=np.int32)
for i, e in enumerate(empties):
    target = Vector(planted[e.sparsedg.marker_vertex])
    if i == 0:
        e.matrix_world = pose.matrix_world @ Matrix.Translation(target)
    else:
        e.location = target
bpy.context.view_layer.update()
posed = mesh_positions(pose)
expected = result.fit(handles=(vertices, planted[vertices]))
on_marker = max(float(np.linalg.norm(posed[v] - planted[v])) for v in vertices)
check(on_marker <= 1e-4 * d, "after a depsgraph update each marker vertex is on its empty (%.2g of the diagonal)" % on_marker)
before, after = rms(shown, planted), rms(posed, planted)
check(after <= 0.5 * before, "the other vertices follow towards frame %d: rms %.4f from %.4f (of the diagonal)"
      % (frame, after / d, before / d))
check(np.abs(posed - expected.pose).max() <= 1e-4 * d, "the mesh is Result.fit(handles=...)'s pose (%.2g of the diagonal)"
      % (np.abs(posed - expected.pose).max() / d))
check(np.allclose(live_pose.read_weights(pose), expected.weights, atol=1e-5),
      "the weights are the fit's: %s" % np.round(live_pose.read_weights(pose), 4))
offset = np.array(pose.sparsedg.offset[:])
keyed = result.reconstruct(live_pose.read_weights(pose)) + offset
check(np.abs(keyed.mean(axis=0) - posed.mean(axis=0)).max() <= 1e-5 * d,
      "the offset %s takes the weights' pose to the fit's centre" % np.round(offset, 4))

# A removed empty is no longer a marker: the fit of the others.
gone = empties[-1].sparsedg.marker_vertex
bpy.data.objects.remove(empties[-1])
bpy.context.view_layer.update()
left = np.array([e.sparsedg.marker_vertex for e in marker_rig.marker_empties(pose)], dtype=np.int32)
expected = result.fit(handles=(left, planted[left]))
check(len(left) == 3 and gone not in left and np.abs(mesh_positions(pose) - expected.pose).max() <= 1e-4 * d,
      "vertex %d's empty removed: the pose is the fit of the %d others" % (gone, len(left)))

# The interactive path (a timer steps it; here stepped by hand): a preview from the weights shown
# while the targets move, then the full fit once they stand still.
moved = marker_rig.marker_empties(pose)[0]
with marker_rig.suspended():
    moved.location = Vector(planted[moved.sparsedg.marker_vertex]) + Vector((0.05 * d, 0, 0))
    bpy.context.view_layer.update()
vertices, targets = marker_rig.marker_handles(pose)
live = marker_rig.LiveFit(pose)
t0 = live.changed_at
stages = []
for now in (t0, t0 + 0.01, t0 + 0.02, t0 + 1.0, t0 + 1.01):
    going = live.step(now)
    stages.append((going, live.thread is not None, live.settled))
    if live.thread is not None:
        live.thread.join(60)
full = result.fit(handles=(vertices, targets))
check(stages[0] == (True, True, False) and stages[1] == (True, False, False) and stages[3] == (True, True, False)
      and stages[4] == (False, False, True), "LiveFit: preview, wait, full fit, settled: %s" % stages)
check(np.abs(mesh_positions(pose) - full.pose).max() <= 1e-4 * d,
      "LiveFit ends on the full fit (%.2g of the diagonal)" % (np.abs(mesh_positions(pose) - full.pose).max() / d))

# 3. Bake Marker Pose: the empties keyed to follow the tube's animation (decomposed frames 0..5
# are scene frames 1..6), baked over frames 2..6.
first, last = scene.frame_start + 1, scene.frame_start + 5
markers = marker_rig.marker_empties(pose)
for f in range(first - 1, last + 1):
    x = result.reproduce_frame(f - scene.frame_start)
    for e in markers:
        e.location = Vector(x[e.sparsedg.marker_vertex])
        e.keyframe_insert("location", frame=f)
job = marker_bake.BakeJob(result, [marker_rig.marker_handles(pose)] * 3)
job.cancel()
job.run()
check(job.cancelled and not job.fits, "a cancelled bake job fits nothing")
done = bpy.ops.sparsedg.bake_markers(use_scene_range=False, frame_start=first, frame_end=last)
action = pose.animation_data.action if pose.animation_data else None
paths = [(live_pose.weight_path(k), 0) for k in range(result.K)] + [(live_pose.OFFSET_PATH, i) for i in range(3)]
curves = [action.fcurves.find(p, index=i) if action else None for p, i in paths]
frames_keyed = [sorted(int(round(k.co[0])) for k in c.keyframe_points) if c else None for c in curves]
check(done == {"FINISHED"} and all(f == list(range(first, last + 1)) for f in frames_keyed),
      "Bake Marker Pose keyed every weight and the offset once per frame %d-%d" % (first, last))
check(not pose.sparsedg.follow_markers, "after the bake Follow Markers is off (the keys play)")
# Playback without the marker handlers: the keys alone give the fit of each frame's empties.
removed = [(h, f) for h, f in marker_rig.HANDLERS if f in h]
for h, f in removed:
    h.remove(f)
worst_keyed, worst_fit, worst_alone, rms_keyed, rms_alone = 0.0, 0.0, 0.0, [], []
for f in (first, first + 2, last):
    scene.frame_set(f)
    x = result.reproduce_frame(f - scene.frame_start)
    vertices = np.array([e.sparsedg.marker_vertex for e in markers], dtype=np.int32)
    fit = marker_rig.MarkerFit(result, vertices, x[vertices])
    shown = mesh_positions(pose)
    worst_keyed = max(worst_keyed, np.abs(shown - fit.keyed_pose()).max() / d)
    worst_fit = max(worst_fit, np.linalg.norm(shown - fit.pose, axis=1).max() / d)
    worst_alone = max(worst_alone, np.linalg.norm(fit.alone - fit.pose, axis=1).max() / d)
    rms_keyed, rms_alone = rms_keyed + [rms(shown, fit.pose) / d], rms_alone + [rms(fit.alone, fit.pose) / d]
for h, f in removed:
    h.append(f)
check(worst_keyed <= 1e-4, "playback at the baked frames shows the keyed fit, weights and offset (%.2g of the diagonal)"
      % worst_keyed)
# What the keys leave of mesh IK's pose (its carry beyond a translation) depends on the markers
# (3 on this tube, frames with a bend): the offset must bring the keyed pose closer than the
# weights alone, at every frame.
check(worst_fit < worst_alone and all(a < b for a, b in zip(rms_keyed, rms_alone)),
      "the keyed pose is closer to mesh IK's than the weights alone: rms %s against %s, worst vertex %.4f against "
      "%.4f of the diagonal" % (np.round(rms_keyed, 4), np.round(rms_alone, 4), worst_fit, worst_alone))

# Follow Markers on again: the markers' fit replaces the keyed pose at the next update, even when
# the empties stand where they stood at the last fit (as unanimated empties do after a bake).
scene.frame_set(last)
marker_rig._fitted[pose.as_pointer()] = marker_rig.marker_handles(pose)
pose.sparsedg.follow_markers = True
bpy.context.view_layer.update()
vertices, targets = marker_rig.marker_handles(pose)
full = result.fit(handles=(vertices, targets))
check(np.abs(mesh_positions(pose) - full.pose).max() <= 1e-4 * d,
      "Follow Markers on again: the pose is the markers' fit at frame %d, not the keys'" % last)
pose.sparsedg.follow_markers = False

# 4. Decompose Again: the earlier keyed weights leave the pose, kept in an action of their own.
keyed_before = len([c for c in action.fcurves if c.data_path.startswith("sparsedg.")])
check(bpy.ops.sparsedg.decompose(source=tube.name, components=3) == {"FINISHED"}, "decompose again, K = 3")
stale = [c.data_path for c in pose.animation_data.action.fcurves if c.data_path.startswith("sparsedg.")]
kept = bpy.data.actions.get("%s weights of an earlier decomposition" % pose.name)
check(not stale, "Decompose Again removed the earlier weight curves from the pose (left: %s)" % stale)
check(kept is not None and kept.use_fake_user and len(kept.fcurves) == keyed_before == result.K + 3,
      "they are kept in the action %s (%d curves)" % (kept and kept.name, len(kept.fcurves) if kept else 0))
check(pose.sparsedg.components == 3 and list(pose.sparsedg.offset) == [0, 0, 0], "the pose: K = 3, no offset")


# 5. The panel, drawn into a layout that records it (background mode draws no panel).
bpy.context.view_layer.objects.active = pose
scene.sparsedg.show_advanced = True
layout = RecordingLayout()
sparsedg_blender.panel.VIEW3D_PT_sparsedg.draw(types.SimpleNamespace(layout=layout), bpy.context)
operators = [item[1] for item in layout.items if item[0] == "operator"]
check("sparsedg.add_markers" in operators and "sparsedg.bake_markers" in operators,
      "the panel has Add Markers from Selection and Bake Marker Pose")
rows = {sparsedg_blender.settings_properties.property_name(r): r for r in live_pose.module_loader.import_sparsedg().settings_table()}
cut = []
for i, item in enumerate(layout.items):
    if item[0] != "prop" or item[1] != scene.sparsedg or item[2] not in rows or item[2] in sparsedg_blender.panel.ON_TOP:
        continue
    row = rows[item[2]]
    if row["type"] in ("bool", "preset"):  # its text, then the rest of its label under it, each fits
        text = [item[3].get("text", row["label"])]
        for following in layout.items[i + 1:]:
            if following[0] != "label" or " ".join(text) == row["label"]:
                break
            text.append(following[1])
        if " ".join(text) != row["label"] or max(map(len, text)) > sparsedg_blender.panel.LINE_CHARS:
            cut.append(item[2])
    elif item[3].get("text") != "" or layout.items[i - 1] != ("label", row["label"]):
        cut.append(item[2])
check(not cut, "the Advanced section's labels stand above their fields, a check box's wrapped to the sidebar's "
      "width (not so: %s)" % cut)

finish("test_blender_markers")
