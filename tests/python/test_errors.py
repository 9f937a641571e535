"""Bad arguments are Python exceptions with the core's messages, never a crash; a cancel leaves
nothing half-written; Ctrl-C interrupts a decomposition."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import sparsedg
from conftest import SOURCE_DIR, bending_tube, data_path


@pytest.mark.parametrize(
    "keywords, message",
    [
        ({"dmn": 0.2}, "unknown keyword 'dmn'; did you mean 'dmin'"),
        ({"dmin": -1}, "dmin must be at least 0"),
        ({"K": 2.5}, "K expects a whole number"),
        ({"K": 0}, "K must be at least 1"),
        ({"iterations": True}, "iterations expects a whole number"),
        ({"method": "pca"}, "method expects dg or vertex, got 'pca'"),
        ({"global_motion": "maybe"}, "global_motion expects on, off or auto"),
        ({"lambda_": -2}, "lambda_ must be at least 0"),
        ({"lambda": "two"}, "lambda expects a number"),
        ({"rho": 0}, "rho must be more than 0"),
        ({"align": "yes"}, "align expects True or False"),
        ({"compat": True, "align": True}, "compat and align exclude each other"),
        ({"K": 5, "components": 6}, "got components twice"),
        ({"dmin": 0.8, "dmax": 0.7}, "d_min"),
        ({"K": 100000}, "K"),
    ],
)
def test_bad_settings_raise_value_error(tube, keywords, message):
    with pytest.raises(ValueError, match=None) as error:
        sparsedg.decompose(tube, **keywords)
    assert message in str(error.value), str(error.value)


def test_bad_arrays_raise_value_error():
    frames, faces = bending_tube(frames=3)
    with pytest.raises(ValueError, match="F x V x 3"):
        sparsedg.Sequence(frames[:, :, :2], faces)
    with pytest.raises(ValueError, match="out of range"):
        sparsedg.Sequence(frames, faces + 1000)
    with pytest.raises(ValueError, match="must be integers"):
        sparsedg.Sequence(frames, faces.astype(float))
    bad = frames.copy()
    bad[1, 7, 2] = np.nan
    with pytest.raises(ValueError, match="vertex 7 has a NaN"):
        sparsedg.Sequence(bad, faces)
    with pytest.raises(ValueError, match="frame names"):
        sparsedg.Sequence(frames, faces, names=["a"])
    with pytest.raises(ValueError, match="needs at least 2|at least 2"):
        sparsedg.decompose(sparsedg.Sequence(frames[:1], faces))
    with pytest.raises(ValueError):
        sparsedg.Sequence(frames, np.array([[0, 0, 1]] + faces.tolist()[1:], dtype=np.int32))  # repeated vertex


def test_bad_pose_arguments_raise_value_error(tube):
    result = sparsedg.decompose(tube, method="vertex", K=3, iterations=2)
    with pytest.raises(ValueError, match="component 3 does not exist"):
        result.reconstruct({3: 1.0})
    with pytest.raises(ValueError, match="must hold 3 numbers"):
        result.reconstruct(np.zeros(4))
    with pytest.raises(ValueError, match="frame 99 is out of range"):
        result.reconstruct(frame=99)
    with pytest.raises(ValueError, match="either handles"):
        result.fit()
    with pytest.raises(ValueError, match="rows, expected"):
        result.fit(target=np.zeros((5, 3)))
    with pytest.raises(ValueError, match="out of range"):
        result.fit(handles=(np.array([10**6]), np.zeros((1, 3))))
    with pytest.raises(ValueError, match="progress must be callable"):
        sparsedg.decompose(tube, progress=5)


def test_file_errors_raise_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        sparsedg.load_result(tmp_path / "missing.h5")
    with pytest.raises(FileNotFoundError):
        sparsedg.load_sequence(tmp_path / "missing")
    (tmp_path / "junk.h5").write_bytes(b"not HDF5 at all")
    with pytest.raises(OSError, match="junk.h5"):
        sparsedg.load_result(tmp_path / "junk.h5")
    # An animation is not a result (told by content).
    with pytest.raises(OSError):
        sparsedg.load_result(data_path("splocs-cyl5k", "splocs-cyl5k.h5"))
    (tmp_path / "empty").mkdir()
    with pytest.raises(OSError, match="empty"):
        sparsedg.load_sequence(tmp_path / "empty")
    with pytest.raises(ValueError, match="must be a path"):
        sparsedg.load_result(42)


def test_cancel_from_progress_leaves_nothing_half_written(tube, tmp_path):
    before = sparsedg.decompose(tube, method="vertex", K=3, iterations=2)
    path = tmp_path / "result.h5"
    before.save(path)
    saved = path.read_bytes()
    stages = []

    def progress(stage, step, objective):
        stages.append(stage)
        return not (stage == "iteration" and step == 2)

    with pytest.raises(sparsedg.Cancelled):
        result = sparsedg.decompose(tube, method="vertex", K=3, iterations=50, tolerance=0, progress=progress)
        result.save(path)  # never reached
    assert stages.count("iteration") == 2 and stages[0] == "preprocess"
    assert path.read_bytes() == saved and os.listdir(tmp_path) == ["result.h5"]
    # A save that fails (the target is a folder) leaves no temporary file either.
    (tmp_path / "folder.h5").mkdir()
    with pytest.raises(OSError):
        before.save(tmp_path / "folder.h5")
    assert sorted(os.listdir(tmp_path)) == ["folder.h5", "result.h5"]


def test_an_exception_in_progress_propagates(tube):
    class Mine(Exception):
        pass

    def progress(stage, step, objective):
        if stage == "init":
            raise Mine("stop here")
        return True

    with pytest.raises(Mine, match="stop here"):
        sparsedg.decompose(tube, K=3, progress=progress)


def test_ctrl_c_interrupts_a_decomposition():
    """SIGINT while the core works (the GIL released, no progress callable): KeyboardInterrupt."""
    script = textwrap.dedent(
        """
        import sys, time, sparsedg
        sequence = sparsedg.load_sequence(sys.argv[1])
        print("started", flush=True)
        start = time.monotonic()
        try:
            sparsedg.decompose(sequence, method="vertex", compat=True, K=50, iterations=100000)
        except KeyboardInterrupt:
            print("interrupted after %.2f s" % (time.monotonic() - start), flush=True)
            sys.exit(0)
        sys.exit(1)
        """
    )
    child = subprocess.Popen([sys.executable, "-c", script, data_path("splocs-cyl5k", "splocs-cyl5k.h5")],
                             stdout=subprocess.PIPE, text=True, env=dict(os.environ))
    assert child.stdout.readline().strip() == "started"
    time.sleep(1.0)  # within the first iterations
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=120)
    print(out)
    assert child.returncode == 0 and "interrupted after" in out
