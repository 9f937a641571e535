"""check_settings() refuses what decompose() refuses, with decompose()'s message, without
decomposing (the Blender add-on checks its operator's properties with it), and returns the
settings decompose() uses; decompose() checks the settings before it reads its input."""
import pytest

import sparsedg

BAD = [
    {"K": 0},
    {"components": 0},
    {"dmin": -1},
    {"dmin": 0.8, "dmax": 0.7},
    {"dmin": 0.5, "dmax": 0.5},
    {"iterations": 0},
    {"lambda_": -2},
    {"rho": 0},
    {"method": "pca"},
    {"compat": True, "align": True},
    {"compat": True, "component_solver": "fast"},
    {"dmn": 0.2},
]


@pytest.mark.parametrize("keywords", BAD, ids=lambda k: ",".join("%s=%s" % kv for kv in k.items()))
def test_check_settings_refuses_as_decompose_does(tube, keywords):
    with pytest.raises(ValueError) as decompose_error:
        sparsedg.decompose(tube, **keywords)
    with pytest.raises(ValueError) as check_error:
        sparsedg.check_settings(**keywords)
    # The same check: the messages differ at most in the function an unknown keyword names.
    expected = str(decompose_error.value).replace("decompose()", "check_settings()")
    assert str(check_error.value) == expected


def test_decompose_checks_the_settings_before_it_reads_the_input(tmp_path):
    missing = tmp_path / "no such file.h5"
    with pytest.raises(ValueError, match="d_max must be finite and larger than d_min"):
        sparsedg.decompose(missing, dmin=0.8, dmax=0.7)
    with pytest.raises(FileNotFoundError):
        sparsedg.decompose(missing, dmin=0.1, dmax=0.7)


def test_check_settings_returns_the_settings_decompose_uses(tube):
    defaults = {row["keyword"]: row["default"] for row in sparsedg.settings_table() if row["type"] != "preset"}
    assert sparsedg.check_settings() == defaults
    for keywords in ({"K": 3, "dmax": 0.5, "iterations": 2}, {"K": 3, "compat": True, "iterations": 2}):
        checked = sparsedg.check_settings(**keywords)
        result = sparsedg.decompose(tube, **keywords)
        assert checked == result.settings
    # A preset's values are in it as decompose() applies them (--compat runs 10 iterations),
    # and an explicit setting still wins over the preset's.
    assert sparsedg.check_settings(compat=True)["iterations"] == 10 != defaults["iterations"]
    assert sparsedg.check_settings(compat=True, iterations=7)["iterations"] == 7
