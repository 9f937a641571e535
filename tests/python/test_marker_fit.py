"""evaluate(markers=...) gives the marker rows of `sparsedg evaluate --markers --csv`."""
import csv

import pytest

import sparsedg
from conftest import run_cli


def test_marker_rows_equal_the_cli(tube_files):
    rows = sparsedg.evaluate(sparsedg.load_sequence(tube_files / "frames"), train_every=3, K=3, method="vertex",
                             markers=[4, 6], marker_frames=3)
    run_cli("evaluate", tube_files / "frames", "--train-every", 3, "-K", 3, "--method", "vertex", "-q",
            "--markers", "4,6", "--marker-frames", 3, "--csv", tube_files / "markers.csv")
    with open(tube_files / "markers.csv") as f:
        cli = [r for r in csv.DictReader(f) if r["markers"]]
    assert len(rows) == 1 and [m["markers"] for m in rows[0]["markers"]] == [4, 6]
    assert [int(r["markers"]) for r in cli] == [4, 6]
    for python, line in zip(rows[0]["markers"], cli):
        assert python["marker_frames"] == 3 and len(python["marker_vertices"]) == python["markers"]
        assert python["marker_vertices"][0] == 0  # farthest-point samples start at vertex 0
        for key, value in line.items():
            if key.startswith(("rest_", "arap_", "weights_", "fit_", "floor_")):
                assert python[key] == pytest.approx(float(value), rel=1e-9, abs=1e-15), key
        # ARAP places its handles exactly; the rest pose is where it is.
        assert python["arap_handle_worst"] < 1e-12
        assert python["rest_rms"] > python["floor_rms"]


def test_marker_vertices_and_bad_values(tube_files):
    sequence = sparsedg.load_sequence(tube_files / "frames")
    rows = sparsedg.evaluate(sequence, train_every=3, K=3, method="vertex", marker_vertices=[5, 50, 100], marker_frames=1)
    assert rows[0]["markers"][0]["marker_vertices"] == [5, 50, 100]
    assert "markers" not in sparsedg.evaluate(sequence, train_every=3, K=3, method="vertex")[0]
    with pytest.raises(ValueError):
        sparsedg.evaluate(sequence, train_every=3, K=3, method="vertex", markers=[4], marker_vertices=[1, 2])
    with pytest.raises(ValueError):
        sparsedg.evaluate(sequence, train_every=3, K=3, method="vertex", markers=[0])
