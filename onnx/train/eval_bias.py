"""The pose bias of a `pvhpose eval` run, from the people.jsonl it leaves per split: per frame the
person nearest the truth's pelvis, raw joints. Prints MPJPE, mean bone lengths against the truth's,
the pelvis's mean error (x, y, z mm, z up) and the pose bias (the mean over joints of the length
of each joint's mean pelvis-relative error).

    python eval_bias.py out/eval/X/test-seen/people.jsonl [more ...]
"""
import json
import sys

import numpy as np

# pelvis-spine, spine-chest, chest-neck, neck-head, upper and lower arms, thighs and shins
BONES = [(0, 1), (1, 2), (2, 3), (3, 4), (7, 8), (8, 9), (13, 14), (14, 15), (18, 19), (19, 20), (22, 23),
         (23, 24)]


def load(path):
    truth, pred = [], []
    for line in open(path):
        d = json.loads(line)
        if not d["people"] or d["truth"] is None:
            continue
        t = np.array(d["truth"])
        truth.append(t)
        pred.append(min((np.array(q["joints_raw"]) for q in d["people"]), key=lambda q: np.linalg.norm(q[0] - t[0])))
    return np.array(truth), np.array(pred)


def bias(truth, pred):
    """(frames, 26, 3) metres each -> MPJPE, the pelvis's mean error (x, y, z) and the pose bias, mm."""
    rel = ((pred - pred[:, :1]) - (truth - truth[:, :1])).mean(0)
    return (np.linalg.norm(truth - pred, axis=2).mean() * 1000, (pred[:, 0] - truth[:, 0]).mean(0) * 1000,
            np.linalg.norm(rel, axis=1).mean() * 1000)


def main(paths):
    for path in paths:
        t, p = load(path)
        bones = lambda x: [np.linalg.norm(x[:, a] - x[:, b], axis=1).mean() for a, b in BONES]
        mpjpe, pelvis, pose = bias(t, p)
        print(f"{path}: {len(t)} frames, MPJPE {mpjpe:.1f} mm")
        print("  bones, truth m:", " ".join(f"{x:.3f}" for x in bones(t)))
        print("  bones, pred m: ", " ".join(f"{x:.3f}" for x in bones(p)))
        print(f"  pelvis error mm {np.round(pelvis, 1)}, pose bias {pose:.1f} mm")


if __name__ == "__main__":
    main(sys.argv[1:])
