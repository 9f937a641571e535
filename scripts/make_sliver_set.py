#!/usr/bin/python3
"""A capture-like set with slivers: some edges of a sequence split next to one end (issue 22).

Captured meshes (scans, performance capture) have a few near-degenerate triangles, and the
capture's per-frame noise on their vertices makes their deformation gradients explode. This
takes a folder of OBJ frames with one connectivity (`sparsedg convert SET.h5 -o FOLDER`) and
writes a copy where `--splits` interior edges (a, b), no two sharing a triangle, are split at
p = (1 - t) a + t b with t drawn uniformly from [--t-min, --t-max]. Each of the edge's two
triangles (a, b, c) and (b, a, d) becomes two, (a, p, c) + (p, b, c) and (b, p, d) + (p, a, d)
(orientation kept): (a, p, c) and (p, a, d) are slivers of quality about t times their parent's.
The new vertex is the same combination of a and b in every frame, plus Gaussian noise of
`--noise` (share of frame 0's bounding-box diagonal) per coordinate and frame, frame 0 included:
the capture noise the other vertices of a noisy set already carry. The other vertices are
written unchanged (17 significant digits, an exact round trip). Seeded: the same arguments give
the same bytes. Needs NumPy (/usr/bin/python3 on Debian).

Quality of a triangle: 4 sqrt(3) area / (sum of squared edge lengths), 1 for an equilateral one.

    scripts/make_sliver_set.py IN_DIR OUT_DIR [--splits 40] [--t-min 0.002] [--t-max 0.02]
                               [--noise 0.0005] [--seed 1]
"""
import argparse
import os
import sys

import numpy as np


def read_obj(path):
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                vertices.append([float(x) for x in parts[1:4]])
            elif parts[0] == "f":
                face = [int(p.split("/")[0]) - 1 for p in parts[1:]]
                if len(face) != 3:
                    sys.exit(f"{path}: only triangles are handled, found a face of {len(face)}")
                faces.append(face)
    return np.array(vertices, dtype=np.float64), np.array(faces, dtype=np.int64)


def quality(x, faces):
    a, b, c = x[faces[:, 0]], x[faces[:, 1]], x[faces[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    squares = (np.sum((b - a) ** 2, axis=1) + np.sum((c - b) ** 2, axis=1) + np.sum((a - c) ** 2, axis=1))
    return 4.0 * np.sqrt(3.0) * area / squares


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--splits", type=int, default=40)
    parser.add_argument("--t-min", type=float, default=0.002)
    parser.add_argument("--t-max", type=float, default=0.02)
    parser.add_argument("--noise", type=float, default=0.0005)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    names = sorted(f for f in os.listdir(args.input) if f.endswith(".obj"))
    if not names:
        sys.exit(f"{args.input}: no .obj frames")
    os.makedirs(args.output, exist_ok=True)
    if os.listdir(args.output):
        sys.exit(f"{args.output}: not empty")
    frames, faces = [], None
    for name in names:
        x, f = read_obj(os.path.join(args.input, name))
        if faces is None:
            faces = f
        elif not np.array_equal(f, faces):
            sys.exit(f"{name}: its faces differ from {names[0]}'s")
        if len(frames) and len(x) != len(frames[0]):
            sys.exit(f"{name}: {len(x)} vertices, {names[0]} has {len(frames[0])}")
        frames.append(x)
    V = len(frames[0])
    diagonal = float(np.linalg.norm(frames[0].max(axis=0) - frames[0].min(axis=0)))
    rng = np.random.default_rng(args.seed)

    # Directed edge (a, b) -> the triangle holding it in this order.
    directed = {}
    for t, (i, j, k) in enumerate(faces):
        for a, b in ((i, j), (j, k), (k, i)):
            directed[(int(a), int(b))] = t
    interior = sorted((a, b) for (a, b) in directed if a < b and (b, a) in directed)
    order = rng.permutation(len(interior))
    used_triangles, used_vertices, chosen = set(), set(), []
    for e in order:
        a, b = interior[e]
        t1, t2 = directed[(a, b)], directed[(b, a)]
        corners = set(int(v) for v in faces[t1]) | set(int(v) for v in faces[t2])
        if t1 in used_triangles or t2 in used_triangles or corners & used_vertices:
            continue
        used_triangles |= {t1, t2}
        used_vertices |= corners
        chosen.append((a, b, t1, t2))
        if len(chosen) == args.splits:
            break
    if len(chosen) < args.splits:
        sys.exit(f"only {len(chosen)} edges without shared triangles or corners, asked for {args.splits}")

    new_faces = [list(map(int, f)) for f in faces]
    ts = rng.uniform(args.t_min, args.t_max, size=len(chosen))
    extra = np.zeros((len(frames), len(chosen), 3))
    slivers = []
    for j, ((a, b, t1, t2), t) in enumerate(zip(chosen, ts)):
        p = V + j
        for f, x in enumerate(frames):
            extra[f, j] = (1.0 - t) * x[a] + t * x[b]
        c = next(int(v) for v in faces[t1] if v != a and v != b)
        d = next(int(v) for v in faces[t2] if v != a and v != b)
        new_faces[t1] = [a, p, c]           # sliver
        new_faces.append([p, b, c])
        new_faces[t2] = [b, p, d]
        new_faces.append([p, a, d])          # sliver
        slivers += [t1, len(new_faces) - 1]
    extra += rng.normal(0.0, args.noise * diagonal, size=extra.shape)
    new_faces = np.array(new_faces, dtype=np.int64)
    out_frames = [np.vstack([x, extra[f]]) for f, x in enumerate(frames)]

    q0 = quality(out_frames[0], new_faces)
    for f, name in enumerate(names):
        with open(os.path.join(args.output, name), "w") as out:
            out.write(f"# {name} of {args.input} with {len(chosen)} edges split at t in [{args.t_min}, {args.t_max}], "
                      f"noise {args.noise} of the diagonal on the new vertices, seed {args.seed}\n")
            out.writelines("v %.17g %.17g %.17g\n" % tuple(v) for v in out_frames[f])
            out.writelines("f %d %d %d\n" % tuple(face + 1) for face in new_faces)
    sq = np.sort(q0[slivers])
    print(f"wrote {len(names)} frames to {args.output}: {len(out_frames[0])} vertices ({len(chosen)} new), "
          f"{len(new_faces)} triangles ({len(slivers)} slivers); frame 0 quality: median {np.median(q0):.3f}, "
          f"{int(np.sum(q0 < 0.1))} below 0.1 (the slivers {sq[0]:.4f}..{sq[-1]:.4f}, median {np.median(sq):.4f}), "
          f"diagonal {diagonal:.6g}")
    print("sliver triangles (0-based):", " ".join(str(s) for s in sorted(slivers)))


if __name__ == "__main__":
    main()
