"""The reference SPLOCS tool's objective trace from Python, and the CLI's result from the same
input: the module calls the core's pipeline as the CLI does."""
import json

import numpy as np

import sparsedg
from conftest import data_path, run_cli


def test_compat_vertex_splocs_gives_the_reference_trace(cylinder):
    result = sparsedg.decompose(cylinder, method="vertex", compat=True, K=50, iterations=10)
    with open(data_path("splocs-cyl5k", "expected.json")) as f:
        expected = json.load(f)["objective_printed_each_iteration"]["K50"]
    objectives = result.objectives
    print("objectives:", " ".join("%.6f" % e for e in objectives))
    assert len(objectives) == 10
    np.testing.assert_allclose(objectives, expected, rtol=1e-5)
    # As the CLI prints it (README, "Performance"): iteration 009, E=2311.259752.
    assert "%.6f" % objectives[-1] == "2311.259752"
    assert abs(result.data_scale - 25.21940985892787) <= 1e-9 * 25.22
    assert result.settings["compat"] is True and result.settings["heat_m"] == 10.0


def close(a, b, share=1e-9):
    """Equal to `share` of the largest magnitude: the CLI's own runs differ by rounding (1e-15 of
    the weights on this tube, 1e-11 on splocs-cyl5k), as its OpenMP reductions add in the order
    the threads finish."""
    return a.shape == b.shape and np.abs(a - b).max() <= share * max(np.abs(b).max(), 1e-300)


def test_decompose_gives_the_cli_result(tube_files):
    """The tube decomposed by Python and by `sparsedg decompose` (dg, K = 4, the defaults)."""
    cli = sparsedg.load_result(tube_files / "cli.h5")
    python = sparsedg.decompose(sparsedg.load_sequence(tube_files / "frames"), K=4)
    assert python.method == cli.method == "dg"
    assert python.settings == cli.settings
    assert np.array_equal(python.faces, cli.faces) and python.frame_names == cli.frame_names
    assert len(python.objectives) == len(cli.objectives)
    for name in ("weights", "components", "objectives"):
        assert close(getattr(python, name), getattr(cli, name)), name
    # Saved by Python and read back: the same arrays.
    python.save(tube_files / "python.h5")
    again = sparsedg.load_result(tube_files / "python.h5")
    for name in ("weights", "components", "objectives", "faces"):
        assert np.array_equal(getattr(again, name), getattr(python, name)), name
    assert again.settings == python.settings
    assert "components    K = 4" in run_cli("info", tube_files / "python.h5")  # the CLI reads it


def test_one_thread_gives_the_cli_bits(tube_files):
    """With one thread the reductions add in one order: Python's decomposition is the CLI's bit for bit."""
    run_cli("decompose", tube_files / "frames", "-o", tube_files / "cli-1thread.h5", "-K", 4, "--threads", 1, "-q")
    cli = sparsedg.load_result(tube_files / "cli-1thread.h5")
    python = sparsedg.decompose(sparsedg.load_sequence(tube_files / "frames"), K=4, threads=1)
    for name in ("weights", "components", "objectives"):
        assert np.array_equal(getattr(python, name), getattr(cli, name)), name


def test_lambda_auto_chooses_as_the_cli(tube_files):
    """lambda_="auto" is --lambda auto: the same choice and the same bits, and the report says it."""
    run_cli("decompose", tube_files / "frames", "-o", tube_files / "cli-auto.h5", "-K", 3, "--threads", 1,
            "--lambda", "auto", "-q")
    cli = sparsedg.load_result(tube_files / "cli-auto.h5")
    python = sparsedg.decompose(sparsedg.load_sequence(tube_files / "frames"), K=3, threads=1, lambda_="auto")
    choice = python.lambda_choice
    assert choice is not None and choice == cli.lambda_choice
    assert [c["lambda"] for c in choice["candidates"]] == [1, 2, 4, 8, 16]
    # Each candidate's dead components: the count `evaluate` makes of a decomposition's (<= K).
    assert all(isinstance(c["dead_components"], int) and 0 <= c["dead_components"] <= 3 for c in choice["candidates"])
    assert choice["chosen"] == python.settings["lambda"]
    assert python.settings["lambda_choice"] == "validation"
    assert np.array_equal(python.weights, cli.weights)
    assert sparsedg.decompose(sparsedg.load_sequence(tube_files / "frames"), K=3).lambda_choice is None


def test_noise_level_is_the_cli_result(tube_files):
    """The training frames' noise level (issue 31) as the CLI's result file keeps it, and its verdict the
    ratio's (the short bending tube reads above 1%: its bends' acceleration is not all smooth over the mesh)."""
    cli = sparsedg.load_result(tube_files / "cli.h5")
    python = sparsedg.decompose(sparsedg.load_sequence(tube_files / "frames"), K=4)
    level = python.noise_level
    assert level is not None and level == cli.noise_level
    assert set(level) == {"jitter", "motion", "ratio", "noisy"}
    print("noise level:", level)
    assert level["noisy"] == (level["ratio"] > 0.01) and level["motion"] > 0
    assert 0 <= level["jitter"] < level["motion"]
