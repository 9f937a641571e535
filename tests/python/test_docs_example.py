"""Every python block of docs/python.md runs as it stands, in order and in one namespace (a later
block continues the example of an earlier one), in a scratch folder that sees the checkout's
data/ as ./data; and what the text says of their output holds."""
import os
import re

import numpy as np

from conftest import SOURCE_DIR


def python_blocks(doc):
    with open(os.path.join(SOURCE_DIR, "docs", doc)) as f:
        return re.findall(r"```python\n(.*?)```", f.read(), re.S)


def test_every_docs_example_runs(tmp_path, capsys, monkeypatch):
    blocks = python_blocks("python.md")
    assert len(blocks) >= 3, "the example, the handles example and the files example"
    (tmp_path / "data").symlink_to(os.path.join(SOURCE_DIR, "data"), target_is_directory=True)
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__main__"}
    for i, block in enumerate(blocks):
        exec(compile(block, "docs/python.md, python block %d" % (i + 1), "exec"), namespace)
    out = capsys.readouterr().out
    print(out)
    assert "iteration 000, E=" in out and "<sparsedg.Result: dg, K = 3, 12 frames, 105 vertices>" in out
    assert (tmp_path / "strip.h5").exists()
    # The handles example: the default (mesh IK's weights, a thin plate) changes the weights and
    # lands the handle; falloff=0 changes the weights alone; falloff=0.2 keeps mesh IK's weights
    # and carries what their blend leaves over the surface, so the handle lands.
    ik, edit, alone = namespace["ik"], namespace["edit"], namespace["alone"]
    assert ik.worst_distance < 1e-6 and np.abs(ik.weights - ik.start).max() > 0
    assert np.array_equal(edit.weights, ik.weights) and np.abs(edit.pose - alone.pose).max() > 0
    assert edit.worst_distance < 1e-6 < alone.worst_distance and edit.falloff == 0.2 and alone.falloff == 0
    assert np.abs(alone.weights - alone.start).max() > 0
    # The files example: the reference SPLOCS tool's trace.
    assert abs(namespace["cyl"].objectives[-1] - 2311.259752) < 1e-5
