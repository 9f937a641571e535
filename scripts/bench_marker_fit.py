#!/usr/bin/env python3
"""What a marker fit costs, as the Blender add-on's empties use it (docs/blender.md, "Posing with
empties"): for a result file and N markers (Euclidean farthest-point samples from vertex 0),
targets from input frames laid rigidly onto frame 0 (Kabsch, the reference placement), times

  full      Result.fit(handles=...): mesh IK from its candidate starts (what a settled empty gets)
  warm      Result.fit(handles=..., weights=w): mesh IK from the last fit's weights only (the
            preview while an empty moves)
  show      Result.reconstruct(w): the pose of the weights alone (what a keyed frame shows)

and the error of the weights alone against the fit's pose (mesh IK's carry, which keys of the
weights do not hold): rms and worst vertex distance over the diagonal of the reference.

    OMP_NUM_THREADS=1 PYTHONPATH=build/python scripts/bench_marker_fit.py RESULT.h5 INPUT \
        [--markers 4,12] [--frames 3] [--repeats 3]

INPUT is what was decomposed (a folder or file that sparsedg.load_sequence reads).
"""
import argparse
import time

import numpy as np

import sparsedg


def farthest_points(x, n):
    chosen = [0]
    distance = np.linalg.norm(x - x[0], axis=1)
    while len(chosen) < n:
        chosen.append(int(np.argmax(distance)))
        distance = np.minimum(distance, np.linalg.norm(x - x[chosen[-1]], axis=1))
    return np.array(chosen)


def laid_onto(frame, reference):
    """`frame` moved rigidly onto `reference` (Kabsch over every vertex)."""
    a, b = frame.mean(axis=0), reference.mean(axis=0)
    u, _, vt = np.linalg.svd((frame - a).T @ (reference - b))
    d = np.sign(np.linalg.det(u @ vt))
    rotation = u @ np.diag([1, 1, d]) @ vt
    return (frame - a) @ rotation + b


def fastest(call, repeats):
    best, value = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        value = call()
        best = min(best, time.perf_counter() - start)
    return best, value


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("result")
    parser.add_argument("input")
    parser.add_argument("--markers", default="4,12")
    parser.add_argument("--frames", type=int, default=3, help="frames the targets come from, spread over the input")
    parser.add_argument("--repeats", type=int, default=3, help="each time is the fastest of this many calls")
    args = parser.parse_args()
    result = sparsedg.load_result(args.result)
    frames = sparsedg.load_sequence(args.input).frames
    reference = result.reference
    diagonal = float(np.linalg.norm(reference.max(axis=0) - reference.min(axis=0)))
    result.reconstruct()  # the factorisation, made once (the add-on keeps it too)
    picks = np.linspace(0, len(frames) - 1, args.frames + 2)[1:-1].astype(int)
    print("%s: %d vertices, K = %d, frames %s" % (args.result, len(reference), result.K, list(picks)))
    print("markers  full_s  warm_s  show_s  weights_only_rms_%  weights_only_worst_%  warm_vs_full_worst_%")
    for n in [int(m) for m in args.markers.split(",")]:
        vertices = farthest_points(reference, n)
        rows = []
        for f in picks:
            targets = laid_onto(frames[f], reference)[vertices]
            handles = (vertices, targets)
            full_s, full = fastest(lambda: result.fit(handles=handles), args.repeats)
            # The preview starts from the weights of a nearby pose: the fit of the targets a little
            # back along the drag (here: halfway from the rest).
            nearby = result.fit(handles=(vertices, 0.5 * (targets + reference[vertices]))).weights
            warm_s, warm = fastest(lambda: result.fit(handles=handles, weights=nearby), args.repeats)
            show_s, alone = fastest(lambda: result.reconstruct(full.weights), args.repeats)
            miss = np.linalg.norm(alone - full.pose, axis=1) / diagonal
            apart = np.linalg.norm(warm.pose - full.pose, axis=1).max() / diagonal
            rows.append((full_s, warm_s, show_s, 100 * np.sqrt(np.mean(miss ** 2)), 100 * miss.max(), 100 * apart))
        median = np.median(np.array(rows), axis=0)
        print("%7d  %6.3f  %6.3f  %6.3f  %18.3f  %20.3f  %20.3f" % (n, *median))


if __name__ == "__main__":
    main()
