#!/usr/bin/env python3
"""data/cloth-figure regenerated: Blender makes the set's first frames again and they match it.

    check_cloth_figure.py BLENDER SPARSEDG SOURCE_DIR SCRATCH_DIR

Runs scripts/make_cloth_figure.py for 3 frames (its 24 frames of settling run first, so frame 0
is the set's frame 0: the figure stands until the walk starts), adds the set's noise with
scripts/make_noisy_creature.py, unpacks data/cloth-figure/cloth-figure.h5 with `sparsedg
convert`, and fails unless the triangles are the set's, index for index, and frame 0's vertices
are the set's to within its noise (0.5% of the diagonal, clean) and exactly (with the noise).
Standard library only.
"""
import math
import os
import shutil
import subprocess
import sys
import time


def read_obj(path):
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                vertices.append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith("f "):
                faces.append(tuple(int(x.split("/")[0]) for x in line.split()[1:]))
    return vertices, faces


def main():
    blender, sparsedg, source, scratch = sys.argv[1:5]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    clean, noisy, stored = (os.path.join(scratch, d) for d in ("clean", "noisy", "stored"))
    started = time.monotonic()
    subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                    os.path.join(source, "scripts", "make_cloth_figure.py"), "--", clean, "--frames", "3"],
                   check=True, stdout=subprocess.DEVNULL)
    print(f"Blender: {time.monotonic() - started:.1f} s")
    subprocess.run([sys.executable, os.path.join(source, "scripts", "make_noisy_creature.py"), clean, noisy,
                    "--noise", "0.0005", "--jitter", "0.001", "--seed", "1"], check=True)
    subprocess.run([sparsedg, "convert", os.path.join(source, "data", "cloth-figure", "cloth-figure.h5"),
                    "-o", stored, "-q"], check=True)
    made, made_faces = read_obj(os.path.join(clean, "frame_000.obj"))
    made_noisy, _ = read_obj(os.path.join(noisy, "frame_000.obj"))
    first = sorted(f for f in os.listdir(stored) if f.endswith(".obj"))[0]
    kept, kept_faces = read_obj(os.path.join(stored, first))
    failures = []
    if len(made) != len(kept):
        failures.append(f"{len(made)} vertices made, the set has {len(kept)}")
    if made_faces != kept_faces:
        failures.append(f"the triangles differ ({len(made_faces)} made, {len(kept_faces)} in the set)")
    if not failures:
        lo = [min(v[a] for v in kept) for a in range(3)]
        hi = [max(v[a] for v in kept) for a in range(3)]
        diagonal = math.dist(lo, hi)
        worst = max(math.dist(a, b) for a, b in zip(made, kept))
        print(f"frame 0: {len(made)} vertices, {len(made_faces)} triangles as in the set; clean frame 0 "
              f"at most {worst / diagonal:.3%} of the diagonal from the set's")
        if worst > 0.005 * diagonal:
            failures.append(f"frame 0 is {worst / diagonal:.3%} of the diagonal off (more than the noise)")
        exact = sum(a != b for a, b in zip(made_noisy, kept))
        if exact:
            failures.append(f"with the noise, {exact} of frame 0's vertices differ from the set's")
    for failure in failures:
        print("FAILED:", failure)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
