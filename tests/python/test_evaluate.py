"""evaluate() gives the rows of `sparsedg evaluate --csv`."""
import csv

import pytest

import sparsedg
from conftest import run_cli


def test_evaluate_equals_the_cli(tube_files):
    rows = sparsedg.evaluate(sparsedg.load_sequence(tube_files / "frames"), train_every=3, K=[2, 3], method="vertex")
    run_cli("evaluate", tube_files / "frames", "--train-every", 3, "-K", "2,3", "--method", "vertex", "-q",
            "--csv", tube_files / "table.csv")
    with open(tube_files / "table.csv") as f:
        expected = list(csv.DictReader(f))
    assert [(r["method"], r["K"]) for r in rows] == [("vertex", 2), ("vertex", 3)]
    for row, cli in zip(rows, expected):
        for key in ("E_rms", "KG", "STED", "STED_s", "STED_t", "support", "support_1pct", "moving_share", "lambda"):
            assert row[key] == pytest.approx(float(cli[key]), rel=1e-9, abs=1e-12), key
        assert row["dead"] == int(cli["dead"]) and row["sequences"] == []


def test_evaluate_fit_pull_equals_the_cli(tube_files):
    rows = sparsedg.evaluate(sparsedg.load_sequence(tube_files / "frames"), train_every=3, K=2, method="vertex",
                             fit_pull=1)
    run_cli("evaluate", tube_files / "frames", "--train-every", 3, "-K", 2, "--method", "vertex", "-q",
            "--fit-pull", 1, "--csv", tube_files / "pulled.csv")
    with open(tube_files / "pulled.csv") as f:
        expected = list(csv.DictReader(f))
    assert rows[0]["E_rms"] == pytest.approx(float(expected[0]["E_rms"]), rel=1e-9)
    plain = sparsedg.evaluate(sparsedg.load_sequence(tube_files / "frames"), train_every=3, K=2, method="vertex")
    assert rows[0]["E_rms"] >= plain[0]["E_rms"] * (1 - 1e-9)
    with pytest.raises(Exception, match="--fit-pull must be finite and >= 0"):
        sparsedg.evaluate(sparsedg.load_sequence(tube_files / "frames"), train_every=3, K=2, method="vertex",
                          fit_pull=-1)


def test_settings_table_lists_every_keyword():
    table = sparsedg.settings_table()
    keywords = [row["keyword"] for row in table]
    for name in ("method", "components", "dmin", "dmax", "lambda", "iterations", "align", "compat", "global_motion",
                 "weight_constraint", "paper"):
        assert name in keywords
    components = table[keywords.index("components")]
    assert components["aliases"] == ["K"] and components["default"] == 50 and components["option"] == "--components"
    assert table[keywords.index("lambda")]["aliases"] == ["lambda_"]
    method = table[keywords.index("method")]
    assert method["type"] == "choice" and [c[0] for c in method["choices"]] == ["dg", "vertex"]
