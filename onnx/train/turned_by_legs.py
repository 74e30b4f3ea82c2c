"""Two `pvhpose eval` runs over the same frames (read once, and read again upright): the frames
whose raw pose changed, grouped by the true legs' tilt from up (mid-ankle to pelvis), with the
mean change in raw MPJPE and how many got worse. A bent-over person's legs stay upright; a body
tilted whole has them along the trunk.

Usage: python turned_by_legs.py BEFORE/people.jsonl AFTER/people.jsonl"""
import sys

import numpy as np

from reading_choice import load

PELVIS, L_ANKLE, R_ANKLE, NECK = 0, 20, 24, 3


def tilt(v):
    return np.degrees(np.arccos(v[2] / np.linalg.norm(v)))


a, b = load(sys.argv[1]), load(sys.argv[2])
rows = []
for i in sorted(set(a) & set(b)):
    if abs(a[i][0] - b[i][0]) <= 1e-3:
        continue
    t = a[i][2]
    legs = t[PELVIS] - (t[L_ANKLE] + t[R_ANKLE]) / 2
    rows.append((tilt(legs), tilt(t[NECK] - t[PELVIS]), b[i][0] - a[i][0]))
r = np.array(rows)
print(f"{len(r)} changed frames, mean change {r[:, 2].mean():+.1f} mm")
for lo, hi in [(0, 30), (30, 60), (60, 181)]:
    m = (r[:, 0] >= lo) & (r[:, 0] < hi)
    if m.sum():
        print(f"legs tilt {lo}-{hi}: {m.sum()} frames, trunk tilt median {np.median(r[m, 1]):.0f}, "
              f"change {r[m, 2].mean():+.1f} mm, worse in {(r[m, 2] > 0).sum()}")
