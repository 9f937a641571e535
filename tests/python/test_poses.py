"""Poses and fits from a result against the CLI's: `sparsedg reconstruct --weights`, `sparsedg
fit --target` and `--handles`, on the result file the CLI wrote."""
import numpy as np
import pytest

import sparsedg
from conftest import diagonal, read_obj_vertices, run_cli


@pytest.fixture(scope="module")
def result(tube_files):
    return sparsedg.load_result(tube_files / "cli.h5")


@pytest.mark.parametrize("weights", [{0: 1.0}, {1: 0.8, 3: -0.5}, {2: 1.0, 0: 0.3}])
def test_reconstruct_equals_the_cli(result, tube_files, weights):
    text = ",".join("%d=%r" % kw for kw in weights.items())
    obj = tube_files / ("pose-%s.obj" % text.replace(",", "_"))
    run_cli("reconstruct", tube_files / "cli.h5", "-o", obj, "--weights", text)
    expected = read_obj_vertices(obj)
    pose = result.reconstruct(weights)
    assert pose.shape == expected.shape and pose.dtype == np.float64
    difference = np.abs(pose - expected).max() / diagonal(expected)
    print("reconstruct %s: max difference %.3g of the diagonal" % (text, difference))
    assert difference <= 1e-9
    # The same weights as a whole array.
    w = np.zeros(result.K)
    for k, v in weights.items():
        w[k] = v
    assert np.abs(result.reconstruct(w) - expected).max() <= 1e-9 * diagonal(expected)


def test_reconstruct_from_a_frame_equals_the_cli(result, tube_files):
    obj = tube_files / "frame5.obj"
    run_cli("reconstruct", tube_files / "cli.h5", "-o", obj, "--frame", 5, "--weights", "1=0.25")
    expected = read_obj_vertices(obj)
    assert np.abs(result.reconstruct({1: 0.25}, frame=5) - expected).max() <= 1e-9 * diagonal(expected)
    # All 0: the rest pose; a frame's reproduction is near that frame.
    rest = result.reconstruct()
    assert np.abs(rest - result.reference).max() <= 1e-6 * diagonal(rest)
    frames = sparsedg.load_sequence(tube_files / "frames").frames
    reproduced = result.reproduce_frame(6)
    assert np.sqrt(((reproduced - frames[6]) ** 2).mean()) <= 0.05 * diagonal(frames[6])


def test_fit_target_equals_the_cli(result, tube_files):
    frames = sparsedg.load_sequence(tube_files / "frames").frames
    out = tube_files / "fit-target.obj"
    printed = run_cli("fit", tube_files / "cli.h5", "--target", tube_files / "frames" / "frame_007.obj", "-o", out)
    fit = result.fit(target=frames[7])
    assert np.abs(fit.pose - read_obj_vertices(out)).max() <= 1e-9 * diagonal(frames[7])
    assert ("E_rms %.4f against" % fit.erms) in printed
    assert fit.erms <= fit.start_erms and fit.weights.shape == (result.K,)


def test_fit_handles_equals_the_cli(result, tube_files):
    target = result.reconstruct({0: 0.7, 2: 0.4})
    handles = {10: target[10], 150: target[150]}
    path = tube_files / "handles.txt"
    path.write_text("".join("%d %r %r %r\n" % (v, *map(float, p)) for v, p in handles.items()))
    out = tube_files / "fit-handles.obj"
    printed = run_cli("fit", tube_files / "cli.h5", "--handles", path, "-o", out)
    fit = result.fit(handles=handles)
    expected = read_obj_vertices(out)
    assert np.abs(fit.pose - expected).max() <= 1e-9 * diagonal(expected)
    assert ("%.4f%% of the diagonal" % (100 * fit.worst_share)) in printed
    pair = result.fit(handles=(np.array(list(handles)), np.array(list(handles.values()))))
    assert np.array_equal(pair.weights, fit.weights)
    # The default is mesh IK (fit/mesh_ik.h): the handles met, no local edit.
    assert fit.falloff == 0 and "mesh IK" in printed and fit.worst_share < 1e-9
    # falloff=0.2, as `--falloff 0.2`: mesh IK's weights first, then the rest carried over the
    # surface within that radius; the radius is printed alike.
    out2 = tube_files / "fit-handles-local.obj"
    printed2 = run_cli("fit", tube_files / "cli.h5", "--handles", path, "--falloff", "0.2", "-o", out2)
    local = result.fit(handles=handles, falloff=0.2)
    assert np.abs(local.pose - read_obj_vertices(out2)).max() <= 1e-9 * diagonal(expected)
    assert local.falloff == 0.2 and "falloff 0.2 of the diagonal" in printed2 and local.worst_share < 1e-9
    # falloff="auto": the data's reach, as `--falloff auto` (the radius printed and returned).
    out3 = tube_files / "fit-handles-auto.obj"
    printed3 = run_cli("fit", tube_files / "cli.h5", "--handles", path, "--falloff", "auto", "-o", out3)
    auto = result.fit(handles=handles, falloff="auto")
    assert np.abs(auto.pose - read_obj_vertices(out3)).max() <= 1e-9 * diagonal(expected)
    assert auto.falloff > 0 and ("falloff %.3g of the diagonal (from the data)" % auto.falloff) in printed3
    # falloff=0: the weights alone, as `--falloff 0`.
    out0 = tube_files / "fit-handles-weights.obj"
    printed0 = run_cli("fit", tube_files / "cli.h5", "--handles", path, "--falloff", "0", "-o", out0)
    alone = result.fit(handles=handles, falloff=0)
    assert np.abs(alone.pose - read_obj_vertices(out0)).max() <= 1e-9 * diagonal(expected)
    assert alone.falloff == 0 and "carried over the surface" not in printed0
    assert not np.array_equal(alone.weights, np.zeros(result.K))
    # The local edit's weights are mesh IK's (the default fit's), its handles on their targets;
    # stillness and mu belong to the weights alone (falloff=0) and are refused with a falloff.
    assert np.array_equal(local.weights, fit.weights) and local.worst_share <= alone.worst_share
    with pytest.raises(ValueError, match="stillness and mu go with falloff=0"):
        result.fit(handles=handles, falloff=0.2, stillness=5)
    assert result.fit(handles=handles, falloff=0, stillness=5).falloff == 0
