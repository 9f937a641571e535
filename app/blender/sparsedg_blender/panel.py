"""The 3D view's sidebar tab "SparseDG": decompose the active mesh (or decompose again the source
of the active pose object) with every setting of the settings table (the method and K on top,
the others in the collapsible Advanced section, grouped as the table groups them), then one slider
per component on its pose object (keyable: hover and press I), and the buttons of
pose_operators.py."""
import os

import bpy

from . import live_pose, module_loader, settings_properties

# Shown above the Advanced section; every other row of the table is shown inside it.
ON_TOP = ("method", "components")

_rows = []  # the settings table (sparsedg.settings_table()), read at registration


def settings_names():
    return [settings_properties.property_name(row) for row in _rows]


def make_scene_settings(sparsedg):
    """What the panel's Decompose button passes: one property per row of the settings table
    (its range enforced), and whether the Advanced section is open. Only the settings that were
    set are passed (given_settings), so that the others keep the table's default or a preset's."""
    props = settings_properties.settings_properties(sparsedg, hard_limits=True) if sparsedg else {}
    props["show_advanced"] = bpy.props.BoolProperty(name="Advanced", default=False,
                                                    description="every other setting of the settings table")
    return type("SparseDGSceneSettings", (bpy.types.PropertyGroup,), {"__annotations__": props})


def decomposable(obj):
    """The mesh the Decompose button decomposes for the active object `obj`, or None."""
    if obj is None or obj.type != "MESH":
        return None
    if obj.sparsedg.role in ("NONE", "SOURCE"):
        return obj
    source = obj.sparsedg.source if obj.sparsedg.role == "POSE" else None
    return source if source is not None and source.sparsedg.role == "SOURCE" else None


class SPARSEDG_OT_reset_settings(bpy.types.Operator):
    bl_idname = "sparsedg.reset_settings"
    bl_label = "Defaults"
    bl_description = "Every setting of the panel back to the settings table's default (presets apply again)"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        settings = context.scene.sparsedg
        for name in settings_names():
            settings.property_unset(name)
        return {"FINISHED"}


def draw_decompose(layout, context, source, again):
    settings = context.scene.sparsedg
    col = layout.column()
    col.label(text="%s, frames %d-%d" % (source.name, context.scene.frame_start, context.scene.frame_end))
    for name in ON_TOP:
        col.prop(settings, name, **({"text": ""} if name == "method" else {}))  # a choice names itself
    col.prop(settings, "show_advanced", icon="TRIA_DOWN" if settings.show_advanced else "TRIA_RIGHT", emboss=False)
    if settings.show_advanced:
        box = col.box()
        group = None
        for row in _rows:
            name = settings_properties.property_name(row)
            if name in ON_TOP:
                continue
            if row["group"] != group:
                group = row["group"]
                box.label(text=group)
            prop = settings.bl_rna.properties[name]
            if prop.type == "BOOLEAN":
                box.prop(settings, name)
            else:  # its label on a line of its own: beside the field the narrow sidebar cuts it
                box.label(text=prop.name)
                box.prop(settings, name, text="")
        box.operator("sparsedg.reset_settings", icon="LOOP_BACK")
    op = col.operator("sparsedg.decompose", text="Decompose Again" if again else "Decompose Animation", icon="MOD_ARMATURE")
    op.source = source.name
    for name, value in settings_properties.given_settings(settings, settings_names()).items():
        setattr(op, name, value)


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
        source = decomposable(obj)
        if source is not None:
            draw_decompose(layout, context, source, again=pose is not None)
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
            if k < len(p.weights):
                col.prop(p.weights[k], "value", text="Component %d" % k, slider=True)
        col = layout.column(align=True)
        col.label(text="As shape keys:")
        col.operator("sparsedg.bake_pose", text="Bake Pose", icon="SHAPEKEY_DATA")
        col.operator("sparsedg.bake_components", text="Bake Components", icon="SHAPEKEY_DATA")
        if p.source is not None:
            col.operator("sparsedg.toggle_source", text="Hide Source" if not p.source.hide_get() else "Show Source",
                         icon="HIDE_OFF")

_registered = []


def register():
    try:
        sparsedg = module_loader.import_sparsedg()
        _rows[:] = sparsedg.settings_table()
    except ImportError:
        sparsedg = None  # the panel says so; no settings
    for c in (make_scene_settings(sparsedg), SPARSEDG_OT_reset_settings, VIEW3D_PT_sparsedg):
        bpy.utils.register_class(c)
        _registered.append(c)
    bpy.types.Scene.sparsedg = bpy.props.PointerProperty(type=_registered[0])


def unregister():
    del bpy.types.Scene.sparsedg
    while _registered:
        bpy.utils.unregister_class(_registered.pop())
    _rows.clear()
