#!/usr/bin/env python3
# Damaged copies of the scene seeds (tests/fuzz/corpus/scene_import: a format byte, then an FBX,
# glb, glTF or Collada file), as a file goes wrong on a disk or in a download: truncated at eighths
# of its length, a few bytes flipped, and 4-byte counts overwritten with huge values. Deterministic
# (a fixed random seed): the same files every run. tests/fuzz/run_fuzz.sh replays them through the
# scene-import fuzz target under ASan + UBSan, which must give no report.
#
#   damage_scenes.py SEED_FOLDER OUTPUT_FOLDER      prints the number of files written
import os
import random
import struct
import sys

seeds, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
rng = random.Random(23)
HUGE = [0xFFFFFFFF, 0x7FFFFFFF, 0x80000000, 0x10000000, 0x0000FFFF, 0x40000000]
written = 0


def write(name, data):
    global written
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
    written += 1


for seed in sorted(os.listdir(seeds)):
    with open(os.path.join(seeds, seed), "rb") as f:
        data = f.read()
    head, body = data[:1], data[1:]
    stem = os.path.splitext(seed)[0]
    for k in range(1, 8):  # truncated
        write(f"{stem}-cut{k}", head + body[: len(body) * k // 8])
    for k in range(10):  # 1 to 8 bytes flipped
        damaged = bytearray(body)
        for _ in range(rng.randint(1, 8)):
            i = rng.randrange(len(damaged))
            damaged[i] ^= rng.randint(1, 255)
        write(f"{stem}-flip{k}", head + bytes(damaged))
    for k in range(10):  # 1 to 3 four-byte counts overwritten with huge values
        damaged = bytearray(body)
        for _ in range(rng.randint(1, 3)):
            i = rng.randrange(0, max(1, len(damaged) - 4)) & ~3
            damaged[i : i + 4] = struct.pack("<I", rng.choice(HUGE))
        write(f"{stem}-count{k}", head + bytes(damaged))
print(written)
