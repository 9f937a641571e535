"""The settings table (sparsedg.settings_table()) as Blender properties: the decompose operator's
and the panel's (SparseDGSceneSettings) are made from it, so neither holds a list of its own.
Their values go to sparsedg.decompose as its keywords and are checked by sparsedg.check_settings,
the module's checks with the module's messages."""
import keyword

import numpy as np

import bpy


def property_name(row):
    """The property of a settings-table row: its keyword (lambda_ for Python's own)."""
    name = row["keyword"]
    return name + "_" if keyword.iskeyword(name) else name


def settings_properties(sparsedg, hard_limits):
    """One Blender property per row of the settings table, with its label, default and help.
    `hard_limits`: the table's range bounds what can be set (the panel); otherwise it bounds
    only the slider (the operator), so that a script's components=0 reaches check_settings and
    is refused rather than clamped to 1."""
    props = {}
    for row in sparsedg.settings_table():
        common = dict(name=row["label"], description=row["help"])
        kind = row["type"]
        if kind in ("bool", "preset"):
            prop = bpy.props.BoolProperty(default=bool(row["default"]), **common)
        elif kind == "int":
            limits = {}
            if row["minimum"] > -2**31:
                limits["min" if hard_limits else "soft_min"] = int(row["minimum"])
            if row["maximum"] < 2**31:
                limits["max" if hard_limits else "soft_max"] = int(row["maximum"])
            prop = bpy.props.IntProperty(default=int(row["default"]), **limits, **common)
        elif kind == "float":
            limits = {}
            if row["minimum"] > -1e300:
                limits["min" if hard_limits else "soft_min"] = row["minimum"]
            if row["maximum"] < 1e300:
                limits["max" if hard_limits else "soft_max"] = row["maximum"]
            prop = bpy.props.FloatProperty(default=float(row["default"]), precision=4, **limits, **common)
        else:  # choice
            items = [(name, label, "") for name, label in row["choices"]]
            prop = bpy.props.EnumProperty(items=items, default=row["default"], **common)
        props[property_name(row)] = prop
    return props


def keyword_value(value):
    """A property's value for sparsedg: Blender keeps floats in single precision (0.1 reads back
    as 0.10000000149), so a float is the shortest decimal that is the same float32 (0.1), the
    value that was typed."""
    if isinstance(value, float):
        return float(np.format_float_scientific(np.float32(value), unique=True))
    return value


def given_settings(owner, names):
    """The keywords for sparsedg.decompose: the properties of `owner` (an operator or the
    panel's settings) that were set, so that presets (compat, paper) keep their own values as on
    the command line."""
    return {name: keyword_value(getattr(owner, name)) for name in names if owner.is_property_set(name)}
