"""The pose bias of a `pvhpose eval` run, from the people.jsonl it leaves per split: per frame the
person nearest the truth's pelvis, raw joints. Prints MPJPE, mean bone lengths against the truth's,
the pelvis's mean error (x, y, z mm, z up) and the pose bias (the mean over joints of the length
of each joint's mean pelvis-relative error), over all frames and apart for the people whose box
the engine shrank (a small person's, `pvhpose::zoom`) and those in the model's box.

    python eval_bias.py out/eval/X/test-seen/people.jsonl [more ...]
"""
import json
import sys

import numpy as np

# pelvis-spine, spine-chest, chest-neck, neck-head, upper and lower arms, thighs and shins
BONES = [(0, 1), (1, 2), (2, 3), (3, 4), (7, 8), (8, 9), (13, 14), (14, 15), (18, 19), (19, 20), (22, 23),
         (23, 24)]


def load(path, edges=False):
    """Truth and raw poses (frames, 26, 3) of the person nearest the truth's pelvis; with `edges`,
    also each one's box edge (m)."""
    truth, pred, edge = [], [], []
    for line in open(path):
        d = json.loads(line)
        if not d["people"] or d["truth"] is None:
            continue
        t = np.array(d["truth"])
        q = min(d["people"], key=lambda q: np.linalg.norm(np.array(q["joints_raw"])[0] - t[0]))
        truth.append(t)
        pred.append(np.array(q["joints_raw"]))
        edge.append(q["box"]["edge_m"])
    out = np.array(truth), np.array(pred)
    return (*out, np.array(edge)) if edges else out


def bias(truth, pred):
    """(frames, 26, 3) metres each -> MPJPE, the pelvis's mean error (x, y, z) and the pose bias, mm."""
    rel = ((pred - pred[:, :1]) - (truth - truth[:, :1])).mean(0)
    return (np.linalg.norm(truth - pred, axis=2).mean() * 1000, (pred[:, 0] - truth[:, 0]).mean(0) * 1000,
            np.linalg.norm(rel, axis=1).mean() * 1000)


def main(paths):
    for path in paths:
        t, p, e = load(path, edges=True)
        bones = lambda x: [np.linalg.norm(x[:, a] - x[:, b], axis=1).mean() for a, b in BONES]
        mpjpe, pelvis, pose = bias(t, p)
        print(f"{path}: {len(t)} frames, MPJPE {mpjpe:.1f} mm")
        print("  bones, truth m:", " ".join(f"{x:.3f}" for x in bones(t)))
        print("  bones, pred m: ", " ".join(f"{x:.3f}" for x in bones(p)))
        print(f"  pelvis error mm {np.round(pelvis, 1)}, pose bias {pose:.1f} mm")
        full = e >= e.max() - 1e-6  # the model's box (the largest the engine gives)
        for name, m in (("model's box", full), ("shrunk box", ~full)):
            if m.any():
                mpjpe, pelvis, pose = bias(t[m], p[m])
                print(f"  {name}: {m.sum()} frames, MPJPE {mpjpe:.1f} mm, pelvis error mm {np.round(pelvis, 1)}, "
                      f"pose bias {pose:.1f} mm")


if __name__ == "__main__":
    main(sys.argv[1:])
