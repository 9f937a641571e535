#!/usr/bin/python3
"""Checks that an HDF5 animation file holds a folder of OBJ frames bit for bit.

Independent of the C++ code that wrote it (`sparsedg convert`, which also compares its own read
back): the OBJ text is parsed here with Python's correctly rounded float(), and every coordinate
must equal the float64 stored in `verts` exactly; faces (1-based OBJ, triangles) must equal
`tris`. Frames are matched in natural order, as the loader sorts them.

    /usr/bin/python3 scripts/verify_packed_data.py FOLDER FILE.h5      (Debian: python3-h5py)
"""
import os
import re
import sys

import h5py
import numpy as np


def natural_key(name):
    return [(0, int(t), t) if t.isdigit() else (1, 0, t) for t in re.split(r"(\d+)", name)]


def read_obj(path):
    vertices, faces = [], []
    with open(path, encoding="ascii") as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                vertices.append([float(t) for t in parts[1:4]])
            elif parts[0] == "f":
                face = [int(t.split("/")[0]) - 1 for t in parts[1:]]
                for i in range(1, len(face) - 1):  # the loader's fan triangulation
                    faces.append([face[0], face[i], face[i + 1]])
    return np.array(vertices, dtype=np.float64), np.array(faces, dtype=np.int64)


def main(folder, packed):
    names = sorted((n for n in os.listdir(folder) if n.lower().endswith(".obj") and not n.startswith(".")),
                   key=natural_key)
    with h5py.File(packed, "r") as f:
        verts, tris = f["verts"], f["tris"][:]
        if verts.dtype != np.float64:
            sys.exit(f"{packed}: verts is {verts.dtype}, not float64")
        if verts.shape[0] != len(names):
            sys.exit(f"{packed}: {verts.shape[0]} frames, the folder has {len(names)}")
        for i, name in enumerate(names):
            v, faces = read_obj(os.path.join(folder, name))
            stored = verts[i]
            if stored.shape != v.shape or not np.array_equal(stored.view(np.uint64), v.view(np.uint64)):
                sys.exit(f"{packed}: frame {i} differs from {name}")
            if i == 0 and not np.array_equal(tris, faces):
                sys.exit(f"{packed}: tris differ from the faces of {name}")
        print(f"{packed}: {len(names)} frames, {verts.shape[1]} vertices, {len(tris)} triangles: "
              f"identical to {folder} (every coordinate bit for bit)")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
