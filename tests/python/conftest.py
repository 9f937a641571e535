"""Fixtures of the Python module's tests (tests/python/CMakeLists.txt runs them with PYTHONPATH
set to the build's python folder, SPARSEDG_CLI to the build's command-line tool and
SPARSEDG_SOURCE_DIR to the checkout)."""
import math
import os
import subprocess

import numpy as np
import pytest

import sparsedg

SOURCE_DIR = os.environ.get("SPARSEDG_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("SPARSEDG_CLI", "sparsedg")


def data_path(*parts):
    return os.path.join(SOURCE_DIR, "data", *parts)


def run_cli(*args):
    """Runs the command-line tool; its stdout. Fails the test with its stderr on an error."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 0, "sparsedg %s: exit %d\n%s" % (" ".join(map(str, args)), done.returncode, done.stderr)
    return done.stdout


def read_obj_vertices(path):
    with open(path) as f:
        return np.array([[float(v) for v in line.split()[1:4]] for line in f if line.startswith("v ")])


def write_obj_frames(folder, frames, faces):
    """Frames as OBJ files frame_000.obj, ... (exact doubles), what `sparsedg decompose` reads."""
    os.makedirs(folder, exist_ok=True)
    for f, x in enumerate(frames):
        with open(os.path.join(folder, "frame_%03d.obj" % f), "w") as out:
            out.writelines("v %r %r %r\n" % tuple(map(float, p)) for p in x)
            out.writelines("f %d %d %d\n" % tuple(t + 1) for t in faces)


def diagonal(x):
    return float(np.linalg.norm(x.max(axis=0) - x.min(axis=0)))


def bending_tube(frames=12, rings=13, segments=12):
    """An open tube along z that bends at two joints (smoothly, skinning-like) and twists a
    little: frames x (rings * segments) x 3, and its triangles."""
    height, radius = 3.0, 0.4
    z = np.linspace(0.0, height, rings)
    a = 2 * math.pi * np.arange(segments) / segments
    rest = np.stack([np.tile(radius * np.cos(a), rings), np.tile(radius * np.sin(a), rings), np.repeat(z, segments)], axis=1)
    faces = []
    for r in range(rings - 1):
        for s in range(segments):
            p, q = r * segments + s, r * segments + (s + 1) % segments
            faces += [(p, q, q + segments), (p, q + segments, p + segments)]
    faces = np.array(faces, dtype=np.int32)

    def bend(x, joint, angle):
        """Rotates about the x axis through height `joint`, blended over a unit of height."""
        t = np.clip(x[:, 2] - joint + 0.5, 0.0, 1.0)[:, None]
        c, s = math.cos(angle), math.sin(angle)
        y, zz = x[:, 1] , x[:, 2] - joint
        rotated = np.stack([x[:, 0], c * y - s * zz, s * y + c * zz + joint], axis=1)
        return (1 - t) * x + t * rotated

    out = []
    for f in range(frames):
        phase = f / max(frames - 1, 1)
        x = bend(rest, 1.0, 0.9 * math.sin(math.pi * phase))
        x = bend(x, 2.0, -0.7 * math.sin(2 * math.pi * phase))
        out.append(x)
    return np.array(out), faces


@pytest.fixture(scope="session")
def tube():
    frames, faces = bending_tube()
    return sparsedg.Sequence(frames, faces)


@pytest.fixture(scope="session")
def tube_files(tmp_path_factory):
    """The tube as an OBJ folder, decomposed by the CLI (dg, K = 4, the defaults otherwise)."""
    folder = tmp_path_factory.mktemp("tube")
    frames, faces = bending_tube()
    write_obj_frames(folder / "frames", frames, faces)
    run_cli("decompose", folder / "frames", "-o", folder / "cli.h5", "-K", 4, "-q")
    return folder


@pytest.fixture(scope="session")
def cylinder():
    """data/splocs-cyl5k: 40 frames of 5,120 vertices, with the reference SPLOCS tool's traces."""
    return sparsedg.load_sequence(data_path("splocs-cyl5k", "splocs-cyl5k.h5"))
