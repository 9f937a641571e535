"""The 3D view's sidebar tab "SparseDG": decompose the active mesh, then one slider per
component on its pose object (keyable: hover and press I), and the buttons of pose_operators.py."""
import os

import bpy

from . import live_pose, module_loader


class SparseDGSceneSettings(bpy.types.PropertyGroup):
    """What the panel's Decompose button passes (every other setting keeps the table's default;
    bpy.ops.sparsedg.decompose takes them all)."""

    components: bpy.props.IntProperty(name="Components", default=10, min=1, max=1000,
                                      description="K, the number of components")
    method: bpy.props.EnumProperty(name="Method", default="dg", items=[
        ("dg", "Deformation gradients", "Huang et al. 2014: per triangle, rotations and stretch"),
        ("vertex", "Vertex SPLOCS", "Neumann et al. 2013: vertex displacements"),
    ])


class VIEW3D_PT_sparsedg(bpy.types.Panel):
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "SparseDG"
    bl_label = "SparseDG"

    def draw(self, context):
        layout = self.layout
        try:
            module_loader.import_sparsedg()
        except ImportError as error:
            layout.label(text="The module sparsedg is missing", icon="ERROR")
            layout.label(text=str(error)[:80])
            return
        obj = context.active_object
        pose = live_pose.pose_object(obj)
        settings = context.scene.sparsedg
        if obj is not None and obj.type == "MESH" and obj.sparsedg.role in ("NONE", "SOURCE"):
            col = layout.column()
            col.label(text="%s, frames %d-%d" % (obj.name, context.scene.frame_start, context.scene.frame_end))
            col.prop(settings, "components")
            col.prop(settings, "method", text="")
            op = col.operator("sparsedg.decompose", text="Decompose Again" if pose else "Decompose Animation", icon="MOD_ARMATURE")
            op.components = settings.components
            op.method = settings.method
        if pose is None:
            if obj is None or obj.type != "MESH":
                layout.label(text="Select an animated mesh")
            return
        p = pose.sparsedg
        box = layout.box()
        box.label(text="%s: %s, K = %d" % (pose.name, p.method, p.components))
        path = live_pose.result_path(pose) or ""
        box.label(text=os.path.basename(path), icon="FILE")
        row = box.row(align=True)
        row.operator("sparsedg.reset_weights")
        row.operator("sparsedg.weights_from_frame", text="From Frame")
        col = layout.column(align=True)
        for k in range(p.components):
            col.prop(pose, '["%s"]' % live_pose.weight_name(k), text="Component %d" % k, slider=True)
        col = layout.column(align=True)
        col.label(text="As shape keys:")
        col.operator("sparsedg.bake_pose", text="Bake Pose", icon="SHAPEKEY_DATA")
        col.operator("sparsedg.bake_components", text="Bake Components", icon="SHAPEKEY_DATA")
        if p.source is not None:
            col.operator("sparsedg.toggle_source", text="Hide Source" if not p.source.hide_get() else "Show Source",
                         icon="HIDE_OFF")

CLASSES = [SparseDGSceneSettings, VIEW3D_PT_sparsedg]


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.Scene.sparsedg = bpy.props.PointerProperty(type=SparseDGSceneSettings)


def unregister():
    del bpy.types.Scene.sparsedg
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
