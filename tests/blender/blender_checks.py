# What the add-on's headless Blender tests share (test_blender_addon.py, test_blender_markers.py):
# the check log and the evaluated mesh. Each test puts this folder on sys.path and imports it.
import sys
import types

import numpy as np

import bpy

failures = []


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + message, flush=True)
    if not condition:
        failures.append(message)


def finish(name):
    """Print the count and leave Blender with 1 when a check failed."""
    print("%s: %d failure(s)" % (name, len(failures)))
    sys.exit(1 if failures else 0)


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


class RecordingLayout:
    """A panel layout that records what a draw() gives it (background mode draws no panel):
    `items` in order, ("label", text), ("prop", data, name, keywords), ("operator", idname, text,
    the operator's properties); and by kind, `labels`, `props` (data, name), `texts` (name -> the
    prop's text) and `ops` (idname, text, properties)."""

    def __init__(self):
        self.items, self.labels, self.props, self.ops, self.texts = [], [], [], [], {}

    def column(self, **kw):
        return self

    row = column

    def box(self):
        return self

    def label(self, **kw):
        self.items.append(("label", kw.get("text")))
        self.labels.append(kw.get("text"))

    def prop(self, data, name, **kw):
        self.items.append(("prop", data, name, kw))
        self.props.append((data, name))
        self.texts[name] = kw.get("text")

    def operator(self, idname, **kw):
        op = types.SimpleNamespace()
        self.items.append(("operator", idname, kw.get("text"), op))
        self.ops.append((idname, kw.get("text"), op))
        return op
