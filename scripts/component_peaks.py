#!/usr/bin/python3
"""Which triangles rule each component of a deformation-gradient result (issue 22's probe).

For every component of RESULT.h5 (`sparsedg decompose ... -o RESULT.h5 --method dg`): its peak
|q| (the largest per-triangle feature norm), its share of triangles at >= 1% of that peak
(support_1pct), and its `--top` largest triangles with their magnitude and rest-shape quality
(4 sqrt(3) area / sum of squared edges, 1 for an equilateral triangle, measured on the result's
reference). Then a summary: how many components have a triangle of quality below `--bad` as their
peak or among their three largest, and which such triangles recur. Needs the Python module and
NumPy: `PYTHONPATH=build/python /usr/bin/python3 scripts/component_peaks.py RESULT.h5`.
"""
import argparse
import collections

import numpy as np
import sparsedg


def quality(x, faces):
    a, b, c = x[faces[:, 0]], x[faces[:, 1]], x[faces[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    squares = np.sum((b - a) ** 2, axis=1) + np.sum((c - b) ** 2, axis=1) + np.sum((a - c) ** 2, axis=1)
    return 4.0 * np.sqrt(3.0) * area / squares


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("result")
    parser.add_argument("--top", type=int, default=5)
    parser.add_argument("--bad", type=float, default=0.1, help="quality below which a triangle is a sliver (0.1)")
    args = parser.parse_args()
    r = sparsedg.load_result(args.result)
    if r.method != "dg":
        raise SystemExit(f"{args.result}: a {r.method} result; the probe reads deformation-gradient components")
    faces = np.asarray(r.faces)
    q = quality(np.asarray(r.reference), faces)
    bad = q < args.bad
    C = np.asarray(r.components)  # K x M x 9
    magnitude = np.linalg.norm(C, axis=2)
    print(f"{args.result}: K = {r.K}, {len(faces)} triangles, {int(bad.sum())} of quality < {args.bad} "
          f"(median quality {np.median(q):.3f})")
    print(f"{'k':>3} {'peak':>9} {'sup_1pct':>8}  top {args.top}: triangle magnitude (quality)")
    peak_bad = top3_bad = 0
    recurring = collections.Counter()
    for k in range(r.K):
        m = magnitude[k]
        peak = m.max()
        order = np.argsort(-m)[: args.top]
        support = float(np.mean(m >= 0.01 * peak)) if peak > 0 else 0.0
        cells = " ".join(f"{i}:{m[i]:.3g}({q[i]:.3f}{'*' if bad[i] else ''})" for i in order)
        print(f"{k:>3} {peak:9.4g} {100 * support:7.1f}%  {cells}")
        if peak > 0 and bad[order[0]]:
            peak_bad += 1
        if peak > 0 and bad[order[:3]].any():
            top3_bad += 1
        recurring.update(int(i) for i in order[:3] if bad[i] and m[i] > 0)
    print(f"components whose peak is a sliver (quality < {args.bad}): {peak_bad} of {r.K}; "
          f"with a sliver among their 3 largest: {top3_bad} of {r.K}")
    common = [f"{i} ({n}x, quality {q[i]:.3f})" for i, n in recurring.most_common(5)]
    print("slivers among the 3 largest, most frequent:", ", ".join(common) if common else "none")


if __name__ == "__main__":
    main()
