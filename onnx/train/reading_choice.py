"""Two `pvhpose eval` runs over the same frames (say, read once and read again upright): per
frame, how much a perfect chooser between their raw poses would gain, and what keeping the one
with the higher silhouette support (`quality`) gives.

Usage: python reading_choice.py BEFORE/people.jsonl AFTER/people.jsonl"""
import json
import sys

import numpy as np


def load(path):
    """Per found frame: the raw MPJPE of the person nearest the truth, their quality and the truth."""
    out = {}
    for line in open(path):
        r = json.loads(line)
        if not r["people"] or "error_mm" not in r:
            continue
        t = np.array(r["truth"])
        p = min(r["people"], key=lambda q: np.linalg.norm(np.array(q["joints_raw"])[0] - t[0]))
        err = np.linalg.norm(np.array(p["joints_raw"]) - t, axis=1).mean() * 1000
        out[r["frame"]] = (err, p["quality"], t)
    return out


def main():
    a, b = load(sys.argv[1]), load(sys.argv[2])
    k = sorted(set(a) & set(b))
    ea, qa = np.array([a[i][0] for i in k]), np.array([a[i][1] for i in k])
    eb, qb = np.array([b[i][0] for i in k]), np.array([b[i][1] for i in k])
    changed = np.abs(ea - eb) > 1e-3
    print(f"{len(k)} frames, {changed.sum()} changed: before {ea.mean():.1f} mm, after {eb.mean():.1f}, "
          f"the better of the two {np.minimum(ea, eb).mean():.1f}, the higher quality "
          f"{np.where(qa > qb, ea, eb).mean():.1f}")
    print(f"changed frames: {(eb < ea)[changed].sum()} better after, {(eb > ea)[changed].sum()} worse; "
          f"the higher quality is the better reading in {((qa > qb) == (ea < eb))[changed].sum()}")


if __name__ == "__main__":
    main()
