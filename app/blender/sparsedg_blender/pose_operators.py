"""The panel's buttons on a pose object: reset the weights, take a frame's weights, bake the
pose or the components as shape keys (for use without the add-on), show or hide the source."""
import numpy as np

import bpy

from . import live_pose


def active_pose(context):
    return live_pose.pose_object(context.active_object)


class PoseOperator:
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return active_pose(context) is not None


def key_weights(pose, weights):
    """Sets the weights (the offset 0) and, where the weights were keyed, keys them at the
    current frame (so that a button's pose is not replaced by the animation at the next frame
    change)."""
    animated = pose.animation_data is not None and pose.animation_data.action is not None
    with live_pose.quiet():
        pose.sparsedg.offset = (0.0, 0.0, 0.0)
    live_pose.set_weights(pose, {k: w for k, w in enumerate(weights)})
    if animated:
        fcurves = pose.animation_data.action.fcurves
        for k in range(len(weights)):
            path = live_pose.weight_path(k)
            if fcurves.find(path):
                pose.keyframe_insert(path)
        if any(fcurves.find(live_pose.OFFSET_PATH, index=i) for i in range(3)):
            pose.keyframe_insert(live_pose.OFFSET_PATH)


class SPARSEDG_OT_reset_weights(PoseOperator, bpy.types.Operator):
    bl_idname = "sparsedg.reset_weights"
    bl_label = "Reset"
    bl_description = "All component weights 0 and no offset: the rest pose (frame 0)"

    def execute(self, context):
        pose = active_pose(context)
        key_weights(pose, np.zeros(pose.sparsedg.components))
        return {"FINISHED"}


def frame_index(pose, scene_frame):
    """The result's frame for a scene frame, or None outside the decomposed range."""
    p = pose.sparsedg
    offset = scene_frame - p.frame_start
    if offset < 0 or offset % p.frame_step:
        return None
    f = offset // p.frame_step
    return f if f < live_pose.result_of(pose).weights.shape[0] else None


class SPARSEDG_OT_weights_from_frame(PoseOperator, bpy.types.Operator):
    bl_idname = "sparsedg.weights_from_frame"
    bl_label = "From Current Frame"
    bl_description = "The weights of the decomposed frame at the scene's current frame"

    def execute(self, context):
        pose = active_pose(context)
        f = frame_index(pose, context.scene.frame_current)
        if f is None:
            self.report({"WARNING"}, "frame %d was not decomposed" % context.scene.frame_current)
            return {"CANCELLED"}
        key_weights(pose, live_pose.result_of(pose).weights[f])
        return {"FINISHED"}


def shapes_object(context, pose):
    """The object that holds the baked shape keys of `pose` (made on first use beside it, its
    Basis the rest pose)."""
    shapes = pose.sparsedg.shapes
    if shapes is not None and shapes.sparsedg.role == "SHAPES":
        return shapes
    mesh = pose.data.copy()
    shapes = bpy.data.objects.new(pose.sparsedg.source.name + " SparseDG shapes" if pose.sparsedg.source else pose.name + " shapes", mesh)
    for collection in pose.users_collection or [context.scene.collection]:
        collection.objects.link(shapes)
    shapes.matrix_world = pose.matrix_world.copy()
    width = max(pose.dimensions.x, 1e-3)
    shapes.location.x += 1.2 * width  # beside the pose object
    s = shapes.sparsedg
    s.role, s.pose, s.source, s.result_path = "SHAPES", pose, pose.sparsedg.source, pose.sparsedg.result_path
    pose.sparsedg.shapes = shapes
    rest = live_pose.result_of(pose).reference
    mesh.vertices.foreach_set("co", rest.astype(np.float32).ravel())
    mesh.update()
    shapes.shape_key_add(name="Basis", from_mix=False)
    return shapes


def set_key(shapes, name, positions):
    key = shapes.data.shape_keys.key_blocks.get(name) or shapes.shape_key_add(name=name, from_mix=False)
    key.data.foreach_set("co", positions.astype(np.float32).ravel())
    shapes.data.update()
    return key


class SPARSEDG_OT_bake_pose(PoseOperator, bpy.types.Operator):
    bl_idname = "sparsedg.bake_pose"
    bl_label = "Bake Pose as Shape Key"
    bl_description = "The current pose (its exact reconstruction) as a new shape key of the baked object"

    def execute(self, context):
        pose = active_pose(context)
        live_pose.show(pose)
        shapes = shapes_object(context, pose)
        x = np.empty(3 * len(pose.data.vertices), dtype=np.float32)
        pose.data.vertices.foreach_get("co", x)
        n = 1
        while "pose %03d" % n in shapes.data.shape_keys.key_blocks:
            n += 1
        key = set_key(shapes, "pose %03d" % n, x.reshape(-1, 3))
        key.value = 0.0
        self.report({"INFO"}, "%s: shape key '%s'" % (shapes.name, key.name))
        return {"FINISHED"}


class SPARSEDG_OT_bake_components(PoseOperator, bpy.types.Operator):
    bl_idname = "sparsedg.bake_components"
    bl_label = "Bake Components as Shape Keys"
    bl_description = ("Each component at weight 1 as a shape key of the baked object, as the glTF export's "
                      "--components writes them: their sum is a linearisation of the reconstruction; a component "
                      "with negative weights has a negated key too. The keys take the current weights")

    def execute(self, context):
        pose = active_pose(context)
        result = live_pose.result_of(pose)
        blend = result.blend_shapes(fps=context.scene.render.fps / context.scene.render.fps_base)
        shapes = shapes_object(context, pose)
        weights = live_pose.read_weights(pose)
        for t, name in enumerate(blend.names):
            key = set_key(shapes, name, blend.rest + blend.deltas[t])
            negative_of = blend.negative_of[t]
            key.slider_min, key.slider_max = 0.0, 1.0
            key.value = max(-weights[negative_of], 0.0) if negative_of >= 0 else max(weights[t], 0.0)
        self.report({"INFO"}, "%s: %d shape keys (linearisation E_rms %.4g)" % (shapes.name, len(blend.names), blend.linearisation_erms))
        return {"FINISHED"}


class SPARSEDG_OT_toggle_source(PoseOperator, bpy.types.Operator):
    bl_idname = "sparsedg.toggle_source"
    bl_label = "Show Source"
    bl_description = "Show or hide the decomposed (source) object"

    @classmethod
    def poll(cls, context):
        pose = active_pose(context)
        return pose is not None and pose.sparsedg.source is not None

    def execute(self, context):
        source = active_pose(context).sparsedg.source
        source.hide_set(not source.hide_get())
        return {"FINISHED"}


CLASSES = [SPARSEDG_OT_reset_weights, SPARSEDG_OT_weights_from_frame, SPARSEDG_OT_bake_pose, SPARSEDG_OT_bake_components,
           SPARSEDG_OT_toggle_source]


# Blender's own pair: registers in order, unregisters in reverse.
register, unregister = bpy.utils.register_classes_factory(CLASSES)
