"""Held-out evaluation of exported models (the training-side check; `pvhpose eval` in the SDK
must agree with it).

    python onnx/train/evaluate.py --models onnx/pvhpose-x1.onnx onnx/pvhpose-x2.onnx \
        onnx/pvhpose-x4.onnx --lstm onnx/pvhpose-lstm-x1.onnx onnx/pvhpose-lstm.onnx \
        onnx/pvhpose-lstm.onnx --data out/synth/test-unseen out/synth/test-seen --out onnx/eval

`--lstm` takes one file for every model, or one per model in `--models`' order (the engine
smooths x1 with its own `pvhpose-lstm-x1.onnx`, the other scales with `pvhpose-lstm.onnx`).

Runs the .onnx files through onnxruntime (batch 1, as shipped) over each data set and reports,
per model and data set:
- MPJPE, mean per-joint position error over the 26 joints, mm, of the raw pose and (for
  sequence data sets, `pvhpose synth --sequence N`) of the LSTM-smoothed pose; overall and per
  action (the clip's library action);
- volume MSE x 1e-3 of the network's output against the truth at the output resolution, and of
  the input up-sampled by plain tricubic (Keys a = -0.5, half-voxel aligned, clamp-to-edge
  borders, unclamped output: the SDK's `resample` and the paper's baseline), and their ratio
  (the paper's Table 4). For x1 the baseline is the input PVH itself.
- the same measures as `pvhpose eval` (cli/src/metrics.rs): MPJPE over the Human3.6M 17-joint
  subset (`H36M17` in sdk/src/skeleton.rs, read from there), PA-MPJPE (per-frame similarity
  alignment, Umeyama, no reflection) over the 26 and the 17 joints, PCK (share of the 26 joints
  within 50 / 100 / 150 mm), raw and with the LSTM; volume IoU at occupancy 0.5 (mean over
  frames) of the network and of the tricubic baseline.
A pose-only model (an encoder-stage export, the paper's "AutoEnc-Front-Half") gets pose rows
only. Writes `eval.json` and `eval.md` to --out.
"""
import argparse
import json
import os
import re
import time

import numpy as np
import onnx
import onnxruntime as ort

import data
import lstm as L


def keys_matrix(n_in, factor, a=-0.5):
    """(n_in * factor, n_in) matrix of 1-D Keys cubic convolution weights with clamped taps."""
    n_out = n_in * factor
    w = np.zeros((n_out, n_in), np.float64)
    for o in range(n_out):
        u = (o + 0.5) / factor - 0.5
        f = int(np.floor(u))
        t = u - f
        for k, d in zip(range(f - 1, f + 3), (1 + t, t, 1 - t, 2 - t)):
            d = abs(d)
            c = ((a + 2) * d - (a + 3)) * d * d + 1 if d <= 1 else (((d - 5) * d + 8) * d - 4) * a
            w[o, min(max(k, 0), n_in - 1)] += c
    return w


def tricubic(vol, factor):
    if factor == 1:
        return vol.astype(np.float64)
    w = keys_matrix(vol.shape[0], factor)
    return np.einsum("ai,bj,ck,ijk->abc", w, w, w, vol.astype(np.float64), optimize=True)


PCK_MM = (50, 100, 150)


def h36m17_matrix():
    """(17, 26) weights: the Human3.6M 17 points as the SDK defines them (`H36M17` in
    sdk/src/skeleton.rs: a canonical joint, or the midpoint of two)."""
    with open(os.path.join(data.REPO, "sdk", "src", "skeleton.rs")) as f:
        src = f.read()
    block = re.search(r"pub const H36M17: \[\(&str, H36mSource\); 17\] = \[(.*?)\n\];", src, re.S).group(1)
    names = data.joint_names()
    snake = lambda camel: re.sub(r"(?<!^)([A-Z])", r"_\1", camel).lower()
    rows = re.findall(r'\("([a-z_]+)", H36mSource::\w+\(([^)]*)\)\)', block)
    assert len(rows) == 17, rows
    m = np.zeros((17, 26))
    for k, (_, args) in enumerate(rows):
        idx = [names.index(snake(a.strip().split("::")[1])) for a in args.split(",")]
        m[k, idx] = 1.0 / len(idx)
    return m


H36M17 = h36m17_matrix()


def pa_align(pred, truth):
    """(N, J, 3) `pred` moved onto `truth` per frame by the least-squares similarity (Umeyama:
    rotation without reflection, uniform scale, translation), as cli/src/metrics.rs does."""
    mx, my = pred.mean(1, keepdims=True), truth.mean(1, keepdims=True)
    x, y = pred - mx, truth - my
    u, s, vt = np.linalg.svd(np.einsum("nji,njk->nik", y, x))  # sum of y x^T; s descending
    d = np.ones_like(s)
    d[:, -1] = np.where(np.linalg.det(u @ vt) < 0, -1.0, 1.0)
    rot = u @ (d[:, :, None] * vt)
    var = (x ** 2).sum(axis=(1, 2))
    scale = np.where(var > 0, (s * d).sum(1) / np.where(var > 0, var, 1), 0.0)
    return scale[:, None, None] * np.einsum("nik,njk->nji", rot, x) + my


def pose_measures(pred, truth):
    """Per-frame MPJPE (26), MPJPE (H36M 17), PA-MPJPE (26, 17), mm, and joints within the PCK
    distances (N, 3)."""
    e = np.linalg.norm(pred - truth, axis=-1)
    p17, t17 = np.einsum("kj,njc->nkc", H36M17, pred), np.einsum("kj,njc->nkc", H36M17, truth)
    pa = lambda p, t: np.linalg.norm(pa_align(p, t) - t, axis=-1).mean(axis=1) * 1000
    return {"e26": e.mean(axis=1) * 1000, "e17": np.linalg.norm(p17 - t17, axis=-1).mean(axis=1) * 1000,
            "pa26": pa(pred, truth), "pa17": pa(p17, t17),
            "within": np.stack([(e * 1000 <= t).sum(axis=1) for t in PCK_MM], axis=1)}


def add_pose_measures(row, m, suffix):
    row[f"mpjpe17{suffix}_mm"] = float(m["e17"].mean())
    row[f"pa_mpjpe{suffix}_mm"] = float(m["pa26"].mean())
    row[f"pa_mpjpe17{suffix}_mm"] = float(m["pa17"].mean())
    for k, t in enumerate(PCK_MM):
        row[f"pck{t}{suffix}"] = float(m["within"][:, k].sum() / (len(m["within"]) * 26))


def iou(a, b, thr=0.5):
    """IoU of the voxels at or above `thr`; 1 when both are empty."""
    p, q = a >= thr, b >= thr
    union = np.logical_or(p, q).sum()
    return 1.0 if union == 0 else float(np.logical_and(p, q).sum() / union)


def meta(path):
    return {p.key: p.value for p in onnx.load(path, load_external_data=False).metadata_props}


class Model:
    def __init__(self, path):
        self.path, self.meta = path, meta(path)
        so = ort.SessionOptions()
        so.intra_op_num_threads, so.inter_op_num_threads = 2, 1
        self.sess = ort.InferenceSession(path, so, providers=["CPUExecutionProvider"])
        self.outputs = [o.name for o in self.sess.get_outputs()]
        self.scale = int(self.meta.get("pvhpose.scale", "1"))
        self.has_volume = "volume" in self.outputs
        self.pose_scale = float(self.meta["pvhpose.pose_scale_m"])
        self.name = os.path.basename(path)
        # A size-cue model reads ln(box edge / edge_m) as a second channel, as the engine fills it.
        cue = self.meta.get("pvhpose.size_cue")
        if cue not in (None, "ln_box_factor"):
            raise SystemExit(f"{path}: unknown pvhpose.size_cue {cue!r}")
        self.size_cue = cue is not None

    def run(self, x, zoom=1.0):
        if self.size_cue:
            x = np.concatenate([x, np.full_like(x, np.log(zoom))], axis=1)
        out = dict(zip(self.outputs, self.sess.run(None, {"pvh": x})))
        return out["pose"].reshape(26, 3) * self.pose_scale, out.get("volume")


def lstm_smooth(sess, pose_scale, raw, center, seq_len, zoom=None):
    """Smoothed poses (N, 26, 3), box frame metres, as the SDK computes them per track (each
    window in units of `pose_scale` times its newest frame's zoom)."""
    x, _, zw = L.windows(raw, raw, center, seq_len, zoom)
    n = len(x)
    out = np.empty((n, 78), np.float32)
    for i in range(n):
        unit = pose_scale * zw[i]
        out[i] = sess.run(None, {"poses": (x[i:i + 1] / unit).astype(np.float32)})[0][0] * unit
    world = raw[:n] + center[:n, None]
    return out.reshape(n, 26, 3) + world[:, :1] - center[:n, None]


def evaluate(model, ds, lstm_sess, lstm_scale, limit=None):
    n = len(ds) if limit is None else min(limit, len(ds))
    res = model.scale * 32
    raw = np.empty((n, 26, 3), np.float64)
    truth = np.empty((n, 26, 3), np.float64)
    mse_net, mse_tri, iou_net, iou_tri = [], [], [], []
    t0 = time.time()
    for i in range(n):
        s, j = ds.index[i]
        shard, res_list = ds.shards[s]
        inp = shard["input"][j].astype(np.float32) / 255
        z = ds.zoom(shard, j)
        raw[i], vol = model.run(inp[None, None], z)
        raw[i] *= z  # a small person's box: the engine scales the pose back
        truth[i] = np.asarray(shard["joints"][j], np.float64)
        if model.has_volume:
            ds.out_res = res
            t = ds.truth(shard, res_list, j).astype(np.float64)
            tri = tricubic(inp, model.scale)
            mse_net.append(np.mean((vol[0, 0].astype(np.float64) - t) ** 2))
            mse_tri.append(np.mean((tri - t) ** 2))
            iou_net.append(iou(vol[0, 0], t))
            iou_tri.append(iou(tri, t))
    secs = time.time() - t0
    err = np.linalg.norm(raw - truth, axis=-1).mean(axis=1) * 1000
    centers = np.concatenate([np.asarray(sh["center"]) for sh, _ in ds.shards])[:n]
    clips = np.concatenate([np.asarray(sh["clip"]) for sh, _ in ds.shards])[:n]
    row = {"model": model.name, "data": ds.manifests[0]["split"], "frames": n,
           "mpjpe_mm": float(err.mean()), "per_frame_mm": err.round(2).tolist(), "seconds": round(secs, 1)}
    m_raw = pose_measures(raw, truth)
    add_pose_measures(row, m_raw, "")
    seq = ds.manifests[0].get("sequence")
    if lstm_sess is not None and seq:
        n_seq = n // seq["len"] * seq["len"]
        sm = lstm_smooth(lstm_sess, lstm_scale, raw[:n_seq], centers[:n_seq], seq["len"], ds.zooms()[:n_seq])
        e2 = np.linalg.norm(sm - truth[:n_seq], axis=-1).mean(axis=1) * 1000
        row["mpjpe_lstm_mm"] = float(e2.mean())
        row["mpjpe_raw_same_frames_mm"] = float(err[:n_seq].mean())
        m_lstm = pose_measures(sm, truth[:n_seq])
        add_pose_measures(row, m_lstm, "_lstm")
        row["per_frame_lstm_mm"] = e2.round(2).tolist()
    else:
        e2 = m_lstm = None
    names = ds.manifests[0]["clips"]
    per = {}
    for c in np.unique(clips):
        clip = names[int(c)]
        key = f"{clip['dataset']}:{clip['action']}"
        m = clips == c
        d = per.setdefault(key, {"frames": 0, "sum": 0.0, "sum_lstm": 0.0, "sum17": 0.0, "sum17_lstm": 0.0})
        d["frames"] += int(m.sum())
        d["sum"] += float(err[m].sum())
        d["sum17"] += float(m_raw["e17"][m].sum())
        if e2 is not None:
            d["sum_lstm"] += float(e2[m[:len(e2)]].sum())
            d["sum17_lstm"] += float(m_lstm["e17"][m[:len(e2)]].sum())
    row["per_action"] = {k: {"frames": v["frames"], "mpjpe_mm": v["sum"] / v["frames"],
                             **({"mpjpe_lstm_mm": v["sum_lstm"] / v["frames"]} if e2 is not None else {}),
                             "mpjpe17_mm": v["sum17"] / v["frames"],
                             **({"mpjpe17_lstm_mm": v["sum17_lstm"] / v["frames"]} if e2 is not None else {})}
                         for k, v in sorted(per.items())}
    if mse_net:
        row["volume_mse_net_e3"] = float(np.mean(mse_net) * 1e3)
        row["volume_mse_tricubic_e3"] = float(np.mean(mse_tri) * 1e3)
        row["volume_mse_ratio"] = float(np.mean(mse_tri) / np.mean(mse_net))
        row["volume_iou_net"] = float(np.mean(iou_net))
        row["volume_iou_tricubic"] = float(np.mean(iou_tri))
    return row


def markdown(rows):
    out = ["| model | data | frames | MPJPE mm | + LSTM mm | vol MSE x1e-3 net | tricubic | ratio |",
           "|---|---|---|---|---|---|---|---|"]
    f = lambda r, k, fmt: (fmt % r[k]) if k in r else "-"
    for r in rows:
        out.append(f"| {r['model']} | {r['data']} | {r['frames']} | {r['mpjpe_mm']:.1f} | "
                   f"{f(r, 'mpjpe_lstm_mm', '%.1f')} | {f(r, 'volume_mse_net_e3', '%.3f')} | "
                   f"{f(r, 'volume_mse_tricubic_e3', '%.3f')} | {f(r, 'volume_mse_ratio', '%.1fx')} |")
    out += ["", "The measures of `pvhpose eval` (H36M-17: the Human3.6M 17-joint subset; PA: Procrustes-aligned; "
            "PCK: % of the 26 joints within 50 / 100 / 150 mm; IoU at 0.5):", "",
            "| model | data | H36M-17 mm | + LSTM | PA mm | + LSTM | PA H36M-17 | + LSTM | PCK 50/100/150 % | + LSTM "
            "| IoU net | tricubic |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    pck = lambda r, s: " / ".join(f"{100 * r[f'pck{t}{s}']:.1f}" for t in PCK_MM) if f"pck50{s}" in r else "-"
    for r in rows:
        out.append(f"| {r['model']} | {r['data']} | {r['mpjpe17_mm']:.1f} | {f(r, 'mpjpe17_lstm_mm', '%.1f')} | "
                   f"{r['pa_mpjpe_mm']:.1f} | {f(r, 'pa_mpjpe_lstm_mm', '%.1f')} | {r['pa_mpjpe17_mm']:.1f} | "
                   f"{f(r, 'pa_mpjpe17_lstm_mm', '%.1f')} | {pck(r, '')} | {pck(r, '_lstm')} | "
                   f"{f(r, 'volume_iou_net', '%.3f')} | {f(r, 'volume_iou_tricubic', '%.3f')} |")
    out += ["", "Per action (MPJPE mm, raw / with LSTM):", "",
            "| model | data | action | frames | raw | LSTM |", "|---|---|---|---|---|---|"]
    for r in rows:
        for k, v in r["per_action"].items():
            out.append(f"| {r['model']} | {r['data']} | {k} | {v['frames']} | {v['mpjpe_mm']:.1f} | "
                       f"{f(v, 'mpjpe_lstm_mm', '%.1f')} |")
    return "\n".join(out) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--models", nargs="+", required=True)
    ap.add_argument("--lstm", nargs="+", default=[],
                    help="one LSTM for every model, or one per model in --models' order")
    ap.add_argument("--data", nargs="+", required=True)
    ap.add_argument("--limit", type=int)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    if len(a.lstm) not in (0, 1, len(a.models)):
        ap.error(f"--lstm: {len(a.lstm)} files for {len(a.models)} models; expected one, or one per model")
    lstms = a.lstm * len(a.models) if len(a.lstm) == 1 else a.lstm
    sessions = {}
    for p in set(lstms):
        sessions[p] = (ort.InferenceSession(p, providers=["CPUExecutionProvider"]),
                       float(meta(p)["pvhpose.pose_scale_m"]))
    rows = []
    for d in a.data:
        ds = data.SynthSet([d])
        for k, p in enumerate(a.models):
            lstm_sess, lstm_scale = sessions[lstms[k]] if lstms else (None, None)
            r = evaluate(Model(p), ds, lstm_sess, lstm_scale, a.limit)
            rows.append(r)
            print({k: v for k, v in r.items() if k not in ("per_frame_mm", "per_frame_lstm_mm", "per_action")}, flush=True)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "eval.json"), "w") as f:
        json.dump({"models": {p: meta(p) for p in a.models},
                   "lstm": dict(zip(a.models, lstms)) if lstms else None, "rows": rows}, f, indent=1)
    with open(os.path.join(a.out, "eval.md"), "w") as f:
        f.write(markdown(rows))
    print(markdown(rows))


if __name__ == "__main__":
    main()
