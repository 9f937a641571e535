#!/usr/bin/env python3
"""How close `sparsedg fit --handles --rigid` lands with few markers on a frame in a placement of
its own (docs/quality.md, "Few markers in a placement of their own"): each case takes a random
input frame, turns it by a random rotation (10-40 degrees about a random axis) and moves it by a
random translation (up to about 5% of the diagonal per axis), gives N random vertices as markers
where the moved frame has them, and runs the fit. Printed per case and as medians over the cases,
in % of the frame's bounding-box diagonal:

  placed   rms vertex distance from the moved frame (what the user gets where the markers are)
  shape    the same after the pose's best rigid fit onto the moved frame (the pose alone)

and the Jacobians the fit formed. Two binaries side by side compare two builds.

    scripts/rigid_markers.py RESULT.h5 FRAMES_DIR build/bin/sparsedg [OTHER_SPARSEDG ...] \
        [--markers 2] [--cases 16] [--seed 7]

FRAMES_DIR holds the OBJ frames RESULT.h5 was decomposed from (e.g. resources/example).
"""
import argparse
import glob
import os
import subprocess
import tempfile

import numpy as np


def read_obj(path):
    with open(path) as f:
        return np.array([line.split()[1:4] for line in f if line.startswith("v ")], float)


def rotation(axis, angle):
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def rms_after_best_rigid_fit(pose, frame):
    a = pose - pose.mean(0)
    b = frame - frame.mean(0)
    u, _, vt = np.linalg.svd(a.T @ b)
    d = np.diag([1, 1, np.sign(np.linalg.det(u @ vt))])
    r = (u @ d @ vt).T
    return np.sqrt(((a @ r.T - b) ** 2).sum(1).mean())


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("result")
    parser.add_argument("frames")
    parser.add_argument("binaries", nargs="+")
    parser.add_argument("--markers", type=int, default=2)
    parser.add_argument("--cases", type=int, default=16)
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()

    frames = sorted(glob.glob(os.path.join(args.frames, "*.obj")))
    if not frames:
        raise SystemExit(f"{args.frames}: no OBJ frames")
    rng = np.random.default_rng(args.seed)
    placed = {b: [] for b in args.binaries}
    shape = {b: [] for b in args.binaries}
    with tempfile.TemporaryDirectory() as tmp:
        markers_file = os.path.join(tmp, "markers.txt")
        pose_file = os.path.join(tmp, "pose.obj")
        for case in range(args.cases):
            name = frames[rng.integers(1, len(frames))]
            frame = read_obj(name)
            diagonal = np.linalg.norm(frame.max(0) - frame.min(0))
            turn = rotation(rng.normal(size=3), np.radians(rng.uniform(10, 40)))
            centre = frame.mean(0)
            moved = (frame - centre) @ turn.T + centre + rng.normal(size=3) * 0.05 * diagonal
            vertices = rng.choice(len(frame), args.markers, replace=False)
            with open(markers_file, "w") as f:
                for v in vertices:
                    f.write("%d %.12g %.12g %.12g\n" % (v, *moved[v]))
            row = [f"{os.path.basename(name)} markers {list(vertices)}"]
            for b in args.binaries:
                run = subprocess.run([b, "fit", args.result, "--handles", markers_file, "--rigid", "-o", pose_file],
                                     capture_output=True, text=True, check=True)
                pose = read_obj(pose_file)
                p = 100 * np.sqrt(((pose - moved) ** 2).sum(1).mean()) / diagonal
                s = 100 * rms_after_best_rigid_fit(pose, moved) / diagonal
                jacobians = next(line for line in run.stdout.splitlines() if "Jacobians" in line).split(", ")[-1].rstrip(")")
                placed[b].append(p)
                shape[b].append(s)
                row.append(f"placed {p:.3f} shape {s:.3f} ({jacobians})")
            print(" | ".join(row))
    for b in args.binaries:
        print(f"{b}: median placed {np.median(placed[b]):.3f}, shape {np.median(shape[b]):.3f} "
              f"(means {np.mean(placed[b]):.3f}, {np.mean(shape[b]):.3f}) over {args.cases} cases")


if __name__ == "__main__":
    main()
