"""What the add-on stores on objects (saved in the .blend): Object.sparsedg.

A decomposed mesh (role SOURCE) points to its pose object; the pose object (role POSE) shows the
deformation-gradient reconstruction of its weights, one keyable custom property per component
("component_00", ...), and knows its result file, source and sampled frames; a baked object
(role SHAPES) holds shape keys made from the pose object."""
import bpy

ROLES = [
    ("NONE", "None", "not made or decomposed by SparseDG"),
    ("SOURCE", "Source", "an animated mesh that was decomposed"),
    ("POSE", "Pose", "shows the reconstruction of its component weights"),
    ("SHAPES", "Shapes", "shape keys baked from a pose object"),
]


class SparseDGObject(bpy.types.PropertyGroup):
    role: bpy.props.EnumProperty(name="Role", items=ROLES, default="NONE")
    result_path: bpy.props.StringProperty(name="Result file", subtype="FILE_PATH",
                                          description="the result file (HDF5) of the decomposition")
    source: bpy.props.PointerProperty(name="Source", type=bpy.types.Object, description="the decomposed mesh object")
    pose: bpy.props.PointerProperty(name="Pose", type=bpy.types.Object, description="the object that shows the pose")
    shapes: bpy.props.PointerProperty(name="Shapes", type=bpy.types.Object, description="the object with baked shape keys")
    frame_start: bpy.props.IntProperty(name="First frame", description="the scene frame of the result's frame 0")
    frame_step: bpy.props.IntProperty(name="Frame step", default=1, min=1)
    components: bpy.props.IntProperty(name="Components", description="K, the number of components")
    method: bpy.props.StringProperty(name="Method")
    signed: bpy.props.BoolProperty(name="Signed weights", description="weights in [-1, 1] rather than [0, 1]")


CLASSES = [SparseDGObject]


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.Object.sparsedg = bpy.props.PointerProperty(type=SparseDGObject)


def unregister():
    del bpy.types.Object.sparsedg
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
