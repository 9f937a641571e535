#!/usr/bin/env python3
"""What a marker fit costs, as the Blender add-on's empties use it (docs/blender.md, "Posing with
empties"): for a result file and N markers (Euclidean farthest-point samples from vertex 0),
targets from input frames laid rigidly onto frame 0 (Kabsch, the reference placement), times

  full      Result.fit(handles=...): mesh IK from its candidate starts (what a settled empty gets)
  preview   Result.fit(handles=..., weights=w): mesh IK from the weights shown only (the preview
            while an empty moves): one marker moved by 1% of the diagonal from the full fit's
            targets, w that fit's weights
  show      Result.reconstruct(w): the pose of the weights alone (what a keyed frame shows)

then how far the preview's pose is from the full fit of the same targets (worst vertex), and
what keys hold of the fit's pose (mesh IK's carry is not in the weights): the weights alone,
and the weights with the offset (the mean of fit pose - weights' pose: what Bake Marker Pose
keys), rms and worst vertex distance; all over the diagonal of the reference, in %.

    OMP_NUM_THREADS=1 PYTHONPATH=build/python scripts/bench_marker_fit.py RESULT.h5 INPUT \
        [--markers 4,12] [--frames 3] [--repeats 3]

Times are the fastest of --repeats calls, in CPU seconds of the process (with one thread the
call's own; wall time is that on an idle core). INPUT is what was decomposed (a folder or file that sparsedg.load_sequence reads).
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
        start = time.process_time()  # CPU time: one thread (OMP_NUM_THREADS=1), steadier on a shared machine
        value = call()
        best = min(best, time.process_time() - start)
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
    print("markers  full_s  preview_s  show_s  preview_vs_full_worst  weights_rms  weights_worst  keyed_rms  keyed_worst")
    for n in [int(m) for m in args.markers.split(",")]:
        vertices = farthest_points(reference, n)
        rows = []
        for f in picks:
            targets = laid_onto(frames[f], reference)[vertices]
            full_s, full = fastest(lambda: result.fit(handles=(vertices, targets)), args.repeats)
            dragged = targets.copy()
            dragged[0, 0] += 0.01 * diagonal
            preview_s, preview = fastest(lambda: result.fit(handles=(vertices, dragged), weights=full.weights), args.repeats)
            settled = result.fit(handles=(vertices, dragged))
            show_s, alone = fastest(lambda: result.reconstruct(full.weights), args.repeats)
            apart = np.linalg.norm(preview.pose - settled.pose, axis=1).max() / diagonal
            miss = np.linalg.norm(alone - full.pose, axis=1) / diagonal
            keyed = alone + (full.pose - alone).mean(axis=0)
            keyed_miss = np.linalg.norm(keyed - full.pose, axis=1) / diagonal
            rows.append((full_s, preview_s, show_s, 100 * apart, 100 * np.sqrt(np.mean(miss ** 2)), 100 * miss.max(),
                         100 * np.sqrt(np.mean(keyed_miss ** 2)), 100 * keyed_miss.max()))
        median = np.median(np.array(rows), axis=0)
        print("%7d  %6.3f  %9.3f  %6.3f  %21.4f  %11.3f  %13.3f  %9.3f  %11.3f" % (n, *median))


if __name__ == "__main__":
    main()
