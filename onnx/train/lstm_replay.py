"""Replay an LSTM file over a `pvhpose eval` run's per-frame poses (`people.jsonl`) in other
frames than the engine used, to choose the frame without running the networks again.

Usage: python lstm_replay.py SPLIT_DIR/people.jsonl pvhpose-lstm-x1.onnx [EDGE_M POSE_SCALE_M]

Each track's history is rebuilt from the raw poses (`joints_raw`; `keep_facing` is off by
default, so the tracker holds them as read), the first pose repeated to fill the window, as
the engine does. Printed: how closely the replay on the rig-aligned box reproduces the run's
own smoothed poses (exact where the run smoothed on that box), then the MPJPE of the raw pose,
of the LSTM on the rig-aligned box, and of the LSTM on the box turned along the newest raw
trunk, always and above each tilt threshold, and per band of the raw trunk's tilt."""
import json
import sys

import numpy as np
import onnxruntime as ort

LOOKBACK = 5


def turn_onto(v):
    """The shortest rotation taking z onto v (a half turn about x for -z)."""
    v = v / np.linalg.norm(v)
    z = np.array([0.0, 0.0, 1.0])
    c = float(v @ z)
    a = np.cross(z, v)
    s = float(np.linalg.norm(a))
    if s < 1e-9:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = a / s
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    th = np.arctan2(s, c)
    return np.eye(3) + np.sin(th) * K + (1 - np.cos(th)) * K @ K


def main():
    path, lstm = sys.argv[1], sys.argv[2]
    edge = float(sys.argv[3]) if len(sys.argv) > 3 else 2.2
    pose_scale = float(sys.argv[4]) if len(sys.argv) > 4 else 1.1
    sess = ort.InferenceSession(lstm)

    def smooth(history, unit, rot):
        o = history[-1][0]
        x = np.stack([((h - o) @ rot) / unit for h in history])
        y = sess.run(None, {"poses": x.reshape(1, LOOKBACK, 78).astype(np.float32)})[0]
        return (y.reshape(26, 3) * unit) @ rot.T + o

    tracks, rows = {}, []
    for line in open(path):
        r = json.loads(line)
        if not r["people"] or "error_mm" not in r:
            continue
        truth = np.array(r["truth"])
        alive = set()
        for p in r["people"]:
            raw = np.array(p["joints_raw"])
            h = tracks.get(p["track"])
            h = [raw] * LOOKBACK if h is None or p["frames_tracked"] == 1 else (h + [raw])[-LOOKBACK:]
            tracks[p["track"]] = h
            alive.add(p["track"])
        tracks = {k: v for k, v in tracks.items() if k in alive}
        p = min(r["people"], key=lambda q: np.linalg.norm(np.array(q["joints_raw"])[0] - truth[0]))
        h = tracks[p["track"]]
        raw = h[-1]
        unit = pose_scale * p["box"]["edge_m"] / edge
        trunk = raw[3] - raw[0]
        tilt = np.degrees(np.arccos(trunk[2] / np.linalg.norm(trunk)))
        as_is = smooth(h, unit, np.eye(3))
        turned = smooth(h, unit, turn_onto(trunk))
        err = lambda q: np.linalg.norm(q - truth, axis=1).mean() * 1000
        run = np.array(p["joints_smoothed"]) if p["joints_smoothed"] else raw
        rows.append((tilt, err(raw), err(as_is), err(turned), np.abs(as_is - run).max()))
    a = np.array(rows)
    tilt, raw, as_is, turned = a[:, 0], a[:, 1], a[:, 2], a[:, 3]
    print(f"{len(a)} frames; the replay on the rig-aligned box is within {np.median(a[:, 4]):.2g} m "
          f"(median; max {a[:, 4].max():.2g}) of the run's smoothed poses")
    print(f"raw {raw.mean():.1f}  LSTM on the rig-aligned box {as_is.mean():.1f}  "
          f"on the turned box always {turned.mean():.1f}")
    for th in (15, 25, 35, 45):
        m = tilt > th
        print(f"turned above {th} degrees ({m.sum()} frames): {np.where(m, turned, as_is).mean():.1f}")
    for lo, hi in [(0, 15), (15, 35), (35, 60), (60, 181)]:
        m = (tilt >= lo) & (tilt < hi)
        if m.sum():
            print(f"raw tilt {lo}-{hi}: {m.sum()} frames, raw {raw[m].mean():.1f}, rig-aligned "
                  f"{as_is[m].mean():.1f}, turned {turned[m].mean():.1f}")


if __name__ == "__main__":
    main()
