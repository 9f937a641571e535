"""What the add-on stores on objects (saved in the .blend): Object.sparsedg.

A decomposed mesh (role SOURCE) points to its pose object; the pose object (role POSE) shows the
deformation-gradient reconstruction of its weights, Object.sparsedg.weights[k].value, one keyable
property per component whose change updates the mesh at once (its update callback), and knows its
result file, source and sampled frames; a baked object (role SHAPES) holds shape keys made from
the pose object; a marker (role MARKER) is an empty in the pose object's marker collection
that holds one vertex of the pose where the empty is (marker_rig.py)."""
import bpy

ROLES = [
    ("NONE", "None", "not made or decomposed by SparseDG"),
    ("SOURCE", "Source", "an animated mesh that was decomposed"),
    ("POSE", "Pose", "shows the reconstruction of its component weights"),
    ("SHAPES", "Shapes", "shape keys baked from a pose object"),
    ("MARKER", "Marker", "an empty that holds a vertex of its pose object where the empty is"),
]


def weight_changed(weight, context):
    from . import live_pose  # registered after this module; imported here, not at load

    live_pose.weight_changed(weight.id_data)


def follow_changed(state, context):
    from . import marker_rig  # registered after this module

    marker_rig.follow_changed(state.id_data)


class SparseDGWeight(bpy.types.PropertyGroup):
    """One component's weight (its name: component_00, ...)."""

    value: bpy.props.FloatProperty(name="Weight", default=0.0, soft_min=-1.0, soft_max=1.0,
                                   step=1, precision=3, update=weight_changed,
                                   description="the weight of the component (keyable); the mesh follows")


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
    weights: bpy.props.CollectionProperty(type=SparseDGWeight, name="Weights",
                                          description="the pose object's component weights, one per component")
    offset: bpy.props.FloatVectorProperty(name="Offset", size=3, subtype="TRANSLATION", update=weight_changed,
                                          description="a translation of the pose in its object's coordinates (keyable): "
                                          "a marker fit's, which the weights do not hold")
    markers: bpy.props.PointerProperty(name="Markers", type=bpy.types.Collection,
                                       description="the collection of the pose object's marker empties")
    follow_markers: bpy.props.BoolProperty(name="Follow Markers", default=True, update=follow_changed,
                                           description="moving a marker empty fits the pose to the markers (mesh IK)")
    marker_vertex: bpy.props.IntProperty(name="Vertex", default=-1,
                                         description="a marker's vertex of its pose object (0-based)")


CLASSES = [SparseDGWeight, SparseDGObject]


_register_classes, _unregister_classes = bpy.utils.register_classes_factory(CLASSES)


def register():
    _register_classes()
    bpy.types.Object.sparsedg = bpy.props.PointerProperty(type=SparseDGObject)


def unregister():
    del bpy.types.Object.sparsedg
    _unregister_classes()
