#!/usr/bin/env python3
"""A capture-like set from clean OBJ frames: per-frame surface noise and a slow jitter.

Captured sequences (scans, performance capture) carry noise that clean skinned or simulated data
has not. This takes any folder of OBJ frames with one connectivity (named for its first use, the
planted creature's frames, written by
`SPARSEDG_CREATURE_DIR=DIR build/tests/test_planted_creature "[write]"`; data/cloth-figure uses
it on the frames of scripts/make_cloth_figure.py) and writes a copy with, per frame, Gaussian
noise of `--noise` (share of frame 0's bounding-box diagonal) on every vertex coordinate and a
smooth per-vertex jitter of `--jitter` (a random phase sinusoid per vertex, so that neighbouring
frames stay correlated as tracking drift does). Frame 0 (the reference) gets the same treatment:
a capture has no clean rest pose. Lines other than vertices and comments (faces) are copied.
Seeded: the same arguments give the same bytes. Standard library only.

    scripts/make_noisy_creature.py IN_DIR OUT_DIR [--noise 0.0005] [--jitter 0.001] [--seed 1]
"""
import argparse
import math
import os
import random
import sys


def read_obj(path):
    vertices, rest = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                vertices.append([float(x) for x in line.split()[1:4]])
            elif not line.startswith("#"):
                rest.append(line)
    return vertices, rest


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--noise", type=float, default=0.0005)
    parser.add_argument("--jitter", type=float, default=0.001)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    frames = sorted(f for f in os.listdir(args.input) if f.endswith(".obj"))
    if not frames:
        sys.exit(f"{args.input}: no .obj frames")
    os.makedirs(args.output, exist_ok=True)
    if os.listdir(args.output):
        sys.exit(f"{args.output}: not empty")
    first, _ = read_obj(os.path.join(args.input, frames[0]))
    lo = [min(v[a] for v in first) for a in range(3)]
    hi = [max(v[a] for v in first) for a in range(3)]
    diagonal = math.sqrt(sum((h - l) ** 2 for h, l in zip(hi, lo)))
    rng = random.Random(args.seed)
    phases = [[rng.uniform(0, 2 * math.pi) for _ in range(3)] for _ in first]
    rates = [rng.uniform(0.05, 0.2) for _ in first]  # cycles per frame
    for index, name in enumerate(frames):
        vertices, rest = read_obj(os.path.join(args.input, name))
        if len(vertices) != len(first):
            sys.exit(f"{name}: {len(vertices)} vertices, frame 0 has {len(first)}")
        lines = [f"# {name} of {args.input} with noise {args.noise} and jitter {args.jitter} of the diagonal, seed {args.seed}\n"]
        for v, vertex in enumerate(vertices):
            moved = [vertex[a] + diagonal * (rng.gauss(0.0, args.noise) +
                                             args.jitter * math.sin(2 * math.pi * rates[v] * index + phases[v][a]))
                     for a in range(3)]
            lines.append("v %.9g %.9g %.9g\n" % tuple(moved))
        with open(os.path.join(args.output, name), "w") as out:
            out.writelines(lines + rest)
    print(f"wrote {len(frames)} frames to {args.output} (diagonal {diagonal:.6g})")


if __name__ == "__main__":
    main()
