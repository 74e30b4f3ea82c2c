"""Held-out evaluation of exported models (the training-side check; `pvhpose eval` in the SDK
must agree with it).

    python onnx/train/evaluate.py --models onnx/pvhpose-x1.onnx onnx/pvhpose-x2.onnx \
        onnx/pvhpose-x4.onnx --lstm onnx/pvhpose-lstm.onnx \
        --data out/synth/test-unseen out/synth/test-seen --out onnx/eval

Runs the .onnx files through onnxruntime (batch 1, as shipped) over each data set and reports,
per model and data set:
- MPJPE, mean per-joint position error over the 26 joints, mm, of the raw pose and (for
  sequence data sets, `pvhpose synth --sequence N`) of the LSTM-smoothed pose; overall and per
  action (the clip's library action);
- volume MSE x 1e-3 of the network's output against the truth at the output resolution, and of
  the input up-sampled by plain tricubic (Keys a = -0.5, half-voxel aligned, clamp-to-edge
  borders, unclamped output: the SDK's `resample` and the paper's baseline), and their ratio
  (the paper's Table 4). For x1 the baseline is the input PVH itself.
A pose-only model (an encoder-stage export, the paper's "AutoEnc-Front-Half") gets pose rows
only. Writes `eval.json` and `eval.md` to --out.
"""
import argparse
import json
import os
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

    def run(self, x):
        out = dict(zip(self.outputs, self.sess.run(None, {"pvh": x})))
        return out["pose"].reshape(26, 3) * self.pose_scale, out.get("volume")


def lstm_smooth(sess, pose_scale, raw, center, seq_len):
    """Smoothed poses (N, 26, 3), box frame metres, as the SDK computes them per track."""
    x, _ = L.windows(raw, raw, center, seq_len)
    n = len(x)
    out = np.empty((n, 78), np.float32)
    for i in range(n):
        out[i] = sess.run(None, {"poses": (x[i:i + 1] / pose_scale).astype(np.float32)})[0][0]
    world = raw[:n] + center[:n, None]
    return out.reshape(n, 26, 3) * pose_scale + world[:, :1] - center[:n, None]


def evaluate(model, ds, lstm_sess, lstm_scale, limit=None):
    n = len(ds) if limit is None else min(limit, len(ds))
    res = model.scale * 32
    raw = np.empty((n, 26, 3), np.float64)
    truth = np.empty((n, 26, 3), np.float64)
    mse_net, mse_tri = [], []
    t0 = time.time()
    for i in range(n):
        s, j = ds.index[i]
        shard, res_list = ds.shards[s]
        inp = shard["input"][j].astype(np.float32) / 255
        raw[i], vol = model.run(inp[None, None])
        truth[i] = np.asarray(shard["joints"][j], np.float64)
        if model.has_volume:
            ds.out_res = res
            t = ds.truth(shard, res_list, j).astype(np.float64)
            mse_net.append(np.mean((vol[0, 0].astype(np.float64) - t) ** 2))
            mse_tri.append(np.mean((tricubic(inp, model.scale) - t) ** 2))
    secs = time.time() - t0
    err = np.linalg.norm(raw - truth, axis=-1).mean(axis=1) * 1000
    centers = np.concatenate([np.asarray(sh["center"]) for sh, _ in ds.shards])[:n]
    clips = np.concatenate([np.asarray(sh["clip"]) for sh, _ in ds.shards])[:n]
    row = {"model": model.name, "data": ds.manifests[0]["split"], "frames": n,
           "mpjpe_mm": float(err.mean()), "per_frame_mm": err.round(2).tolist(), "seconds": round(secs, 1)}
    seq = ds.manifests[0].get("sequence")
    if lstm_sess is not None and seq:
        n_seq = n // seq["len"] * seq["len"]
        sm = lstm_smooth(lstm_sess, lstm_scale, raw[:n_seq], centers[:n_seq], seq["len"])
        e2 = np.linalg.norm(sm - truth[:n_seq], axis=-1).mean(axis=1) * 1000
        row["mpjpe_lstm_mm"] = float(e2.mean())
        row["mpjpe_raw_same_frames_mm"] = float(err[:n_seq].mean())
    else:
        e2 = None
    names = ds.manifests[0]["clips"]
    per = {}
    for c in np.unique(clips):
        clip = names[int(c)]
        key = f"{clip['dataset']}:{clip['action']}"
        m = clips == c
        d = per.setdefault(key, {"frames": 0, "sum": 0.0, "sum_lstm": 0.0})
        d["frames"] += int(m.sum())
        d["sum"] += float(err[m].sum())
        if e2 is not None:
            d["sum_lstm"] += float(e2[m[:len(e2)]].sum())
    row["per_action"] = {k: {"frames": v["frames"], "mpjpe_mm": v["sum"] / v["frames"],
                             **({"mpjpe_lstm_mm": v["sum_lstm"] / v["frames"]} if e2 is not None else {})}
                         for k, v in sorted(per.items())}
    if mse_net:
        row["volume_mse_net_e3"] = float(np.mean(mse_net) * 1e3)
        row["volume_mse_tricubic_e3"] = float(np.mean(mse_tri) * 1e3)
        row["volume_mse_ratio"] = float(np.mean(mse_tri) / np.mean(mse_net))
    return row


def markdown(rows):
    out = ["| model | data | frames | MPJPE mm | + LSTM mm | vol MSE x1e-3 net | tricubic | ratio |",
           "|---|---|---|---|---|---|---|---|"]
    f = lambda r, k, fmt: (fmt % r[k]) if k in r else "-"
    for r in rows:
        out.append(f"| {r['model']} | {r['data']} | {r['frames']} | {r['mpjpe_mm']:.1f} | "
                   f"{f(r, 'mpjpe_lstm_mm', '%.1f')} | {f(r, 'volume_mse_net_e3', '%.3f')} | "
                   f"{f(r, 'volume_mse_tricubic_e3', '%.3f')} | {f(r, 'volume_mse_ratio', '%.1fx')} |")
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
    ap.add_argument("--lstm")
    ap.add_argument("--data", nargs="+", required=True)
    ap.add_argument("--limit", type=int)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    lstm_sess = lstm_scale = None
    if a.lstm:
        lstm_sess = ort.InferenceSession(a.lstm, providers=["CPUExecutionProvider"])
        lstm_scale = float(meta(a.lstm)["pvhpose.pose_scale_m"])
    rows = []
    for d in a.data:
        ds = data.SynthSet([d])
        for p in a.models:
            r = evaluate(Model(p), ds, lstm_sess, lstm_scale, a.limit)
            rows.append(r)
            print({k: v for k, v in r.items() if k not in ("per_frame_mm", "per_action")}, flush=True)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "eval.json"), "w") as f:
        json.dump({"models": {p: meta(p) for p in a.models}, "lstm": a.lstm, "rows": rows}, f, indent=1)
    with open(os.path.join(a.out, "eval.md"), "w") as f:
        f.write(markdown(rows))
    print(markdown(rows))


if __name__ == "__main__":
    main()
