"""Temporal smoothing (the paper's Sec. 3.4): a 2-layer LSTM reads the last 5 raw poses of a
track and gives the current pose.

The frame it works in (the SDK builds the same, see `pvhpose.frame` in the model metadata):
grid axes (z up; for a z-up rig the world's axes), origin at the *newest* raw pelvis, metres
divided by `pose_scale_m` (half the 2.2 m box edge). Poses come from the autoencoder in each
frame's own box frame; adding the box centre puts them in one frame across the window, and
subtracting the newest pelvis makes the input independent of where the person stands.

Input `poses` (1, 5, 78), oldest first; output `pose` (1, 78), the smoothed newest pose in the
same frame. The network predicts a correction to the newest raw pose (output layer initialised
at zero: it starts as the identity). At a track's start the window is filled by repeating the
first pose, as the SDK does.

    # poses of a trained model over sequence data sets (pvhpose synth --sequence 20)
    python onnx/train/lstm.py predict --ckpt onnx/train/runs/rt-x1/best.pt \
        --data out/synth/train-seq --out out/lstm/train-x1.npz
    # train on one or more prediction files, validate on others
    python onnx/train/lstm.py train --train out/lstm/train-*.npz --val out/lstm/val-x1.npz \
        --out onnx/train/runs/lstm --minutes 10
    # export (opset 17, batch 1, metadata) and check onnxruntime against PyTorch
    python onnx/train/lstm.py export --ckpt onnx/train/runs/lstm/best.pt --out onnx/pvhpose-lstm.onnx
"""
import argparse
import copy
import json
import os
import signal
import time
import warnings

import numpy as np
import onnx
import torch
import torch.nn as nn

import data
import export as X

LOOKBACK = 5
POSE_DIM = 78


class PoseLSTM(nn.Module):
    def __init__(self, hidden=256, layers=2, dropout=0.0):
        super().__init__()
        self.lstm = nn.LSTM(POSE_DIM, hidden, layers, batch_first=True, dropout=dropout)
        self.out = nn.Linear(hidden, POSE_DIM)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def forward(self, x):
        h, _ = self.lstm(x)
        return x[:, -1] + self.out(h[:, -1])


def sequences(manifest):
    seq = manifest.get("sequence")
    if not seq:
        raise SystemExit(f"{manifest['root']}: not a sequence data set (make it with --sequence N)")
    return seq["len"]


def windows(raw, truth, center, seq_len, zoom=None):
    """Windows over runs of `seq_len` frames. raw/truth: (N, 26, 3) box-frame metres; center:
    (N, 3); zoom: (N,) each frame's box edge over the model's (None: all 1). Returns inputs
    (M, 5, 78) and targets (M, 78) in the LSTM frame (unscaled metres) and each window's zoom
    (M,): its newest frame's, by which the SDK divides the window beside `pose_scale_m` (a small
    person's motion seen at an adult's size, as the autoencoder saw their hull)."""
    n = len(raw) // seq_len * seq_len
    world = raw[:n] + center[:n, None]
    true_w = truth[:n] + center[:n, None]
    zoom = np.ones(n) if zoom is None else np.asarray(zoom, np.float64)[:n]
    xs, ys, zs = [], [], []
    for s in range(0, n, seq_len):
        for t in range(seq_len):
            idx = [max(s, s + t - k) for k in range(LOOKBACK - 1, -1, -1)]
            origin = world[s + t, 0]
            xs.append(world[idx] - origin)
            ys.append(true_w[s + t] - origin)
            zs.append(zoom[s + t])
    return (np.stack(xs).reshape(-1, LOOKBACK, POSE_DIM), np.stack(ys).reshape(-1, POSE_DIM),
            np.array(zs, np.float64))


def cmd_predict(a):
    import model as M
    ck = torch.load(a.ckpt, map_location="cpu", weights_only=False)
    args = ck["args"]
    net = M.from_args(args)
    net.load_state_dict(ck["model"])
    net.eval()
    torch.set_num_threads(a.threads)
    ds = data.SynthSet(a.data, input_scale=M.input_scale(args["profile"], args["scale"]),
                       size_cue=bool(args.get("size_cue")))
    seq_len = {sequences(m) for m in ds.manifests}
    if len(seq_len) != 1:
        raise SystemExit(f"data sets with different sequence lengths {seq_len}")
    raws, truths, centers, clips = [], [], [], []
    zoom = ds.zooms()
    with torch.no_grad():
        for s in range(0, len(ds), 64):
            items = [ds[i] for i in range(s, min(s + 64, len(ds)))]
            x = torch.stack([it[0] for it in items])
            unit = ds.pose_scale * zoom[s:s + len(items), None, None]
            raws.append(net.encode(x).numpy().reshape(-1, 26, 3) * unit)
            truths.append(np.stack([it[2].numpy() for it in items]).reshape(-1, 26, 3) * unit)
    for sh, _ in ds.shards:
        centers.append(np.asarray(sh["center"], np.float64))
        clips.append(np.asarray(sh["clip"]))
    raw, truth = np.concatenate(raws), np.concatenate(truths)
    center = np.concatenate(centers)[: len(raw)]
    err = np.linalg.norm(raw - truth, axis=-1).mean() * 1000
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    np.savez(a.out, raw=raw.astype(np.float32), truth=truth.astype(np.float32), center=center,
             clip=np.concatenate(clips)[: len(raw)], seq_len=seq_len.pop(), pose_scale=ds.pose_scale,
             zoom=zoom[: len(raw)],
             source=a.ckpt)
    print(f"{a.out}: {len(raw)} frames, raw MPJPE {err:.1f} mm")


def load_windows(paths):
    """Windows of prediction files, each divided by `pose_scale` times its zoom (older files,
    without one: 1); the scale returned is the plain `pose_scale`, for reporting in mm (a small
    person's error, in their zoomed units, is then counted a little small)."""
    xs, ys, scale = [], [], None
    for p in paths:
        z = np.load(p)
        x, y, zw = windows(z["raw"], z["truth"], z["center"], int(z["seq_len"]),
                           z["zoom"] if "zoom" in z.files else None)
        scale = float(z["pose_scale"])
        xs.append(x / zw[:, None, None])
        ys.append(y / zw[:, None])
    return (torch.from_numpy(np.concatenate(xs) / scale).float(),
            torch.from_numpy(np.concatenate(ys) / scale).float(), scale)


def mpjpe_mm(pred, y, scale):
    return float((pred - y).reshape(len(y), -1, 3).norm(dim=-1).mean()) * scale * 1000


def cmd_train(a):
    torch.set_num_threads(a.threads)
    torch.manual_seed(a.seed)
    xt, yt, scale = load_windows(a.train)
    xv, yv, _ = load_windows(a.val)
    net = PoseLSTM(a.hidden, a.layers, a.dropout)
    opt = torch.optim.AdamW(net.parameters(), lr=a.lr, weight_decay=a.weight_decay)
    os.makedirs(a.out, exist_ok=True)
    with torch.no_grad():
        raw_v = mpjpe_mm(xv[:, -1], yv, scale)
    print(f"{len(xt)} training windows, {len(xv)} validation; validation raw MPJPE {raw_v:.2f} mm", flush=True)
    stop = []
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.append(1))
    t0, best, epoch, log = time.time(), float("inf"), 0, []
    rng = np.random.default_rng(a.seed)
    while not stop and time.time() - t0 < a.minutes * 60 and epoch < a.epochs:
        net.train()
        order = rng.permutation(len(xt))
        for g in opt.param_groups:
            g["lr"] = a.lr * (0.05 + 0.95 * 0.5 * (1 + np.cos(np.pi * min(epoch / a.epochs, 1))))
        losses = []
        for s in range(0, len(order) - a.batch + 1, a.batch):
            i = torch.from_numpy(order[s:s + a.batch])
            x, y = xt[i], yt[i]
            if a.rot_aug:  # the frame is translation-free; a random turn about z adds headings
                ang = torch.from_numpy(rng.uniform(0, 2 * np.pi, len(i))).float()
                c, sn = torch.cos(ang)[:, None], torch.sin(ang)[:, None]
                x, y = x.reshape(len(i), LOOKBACK, 26, 3).clone(), y.reshape(len(i), 26, 3).clone()
                x0, x1 = x[..., 0].clone(), x[..., 1].clone()
                x[..., 0], x[..., 1] = c[:, None] * x0 - sn[:, None] * x1, sn[:, None] * x0 + c[:, None] * x1
                y0, y1 = y[..., 0].clone(), y[..., 1].clone()
                y[..., 0], y[..., 1] = c * y0 - sn * y1, sn * y0 + c * y1
                x, y = x.reshape(len(i), LOOKBACK, POSE_DIM), y.reshape(len(i), POSE_DIM)
            loss = nn.functional.mse_loss(net(x), y)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            losses.append(loss.item())
        net.eval()
        with torch.no_grad():
            v = mpjpe_mm(net(xv), yv, scale)
        log.append({"epoch": epoch, "time_s": round(time.time() - t0, 1), "loss": float(np.mean(losses)),
                    "val_mpjpe_mm": round(v, 2), "val_raw_mpjpe_mm": round(raw_v, 2)})
        print(json.dumps(log[-1]), flush=True)
        if v < best:
            best = v
            torch.save({"model": net.state_dict(), "args": vars(a), "epoch": epoch, "val_mpjpe_mm": v,
                        "val_raw_mpjpe_mm": raw_v, "pose_scale": scale}, os.path.join(a.out, "best.pt"))
        epoch += 1
    with open(os.path.join(a.out, "log.json"), "w") as f:
        json.dump(log, f, indent=1)
    print(f"best validation MPJPE {best:.2f} mm (raw {raw_v:.2f} mm)")


def cmd_export(a):
    ck = torch.load(a.ckpt, map_location="cpu", weights_only=False)
    net = PoseLSTM(ck["args"]["hidden"], ck["args"]["layers"])
    net.load_state_dict(ck["model"])
    net.eval()
    x = torch.zeros(1, LOOKBACK, POSE_DIM)
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.onnx.export(copy.deepcopy(net), (x,), a.out, input_names=["poses"], output_names=["pose"],
                          opset_version=X.OPSET, dynamo=False, external_data=False)
    m = onnx.load(a.out)
    scale = ck["pose_scale"]
    meta = {
        "pvhpose.format_version": X.FORMAT_VERSION,
        "pvhpose.profile": "lstm",
        "pvhpose.stage": "lstm",
        "pvhpose.input_name": "poses",
        "pvhpose.input_layout": f"poses: (1, {LOOKBACK}, 78) float32, oldest first, joint-major (x, y, z)",
        "pvhpose.pose_output": "pose: (1, 78) float32, the smoothed newest pose in the same frame",
        "pvhpose.lookback": str(LOOKBACK),
        "pvhpose.frame": "grid axes (z up), origin at the newest raw pelvis (joint 0), divided by pose_scale_m; "
                         "a track's first poses are repeated to fill the window",
        "pvhpose.pose_scale_m": repr(scale),
        "pvhpose.hidden": str(ck["args"]["hidden"]),
        "pvhpose.layers": str(ck["args"]["layers"]),
        "pvhpose.joints": ",".join(data.joint_names()),
        "pvhpose.training_data": json.dumps({"train": ck["args"]["train"], "val": ck["args"]["val"]}),
        "pvhpose.val_mpjpe_mm": f"{ck['val_mpjpe_mm']:.2f}",
        "pvhpose.git_commit": X.git_commit(),
        "pvhpose.opset": str(X.OPSET),
    }
    for k, v in meta.items():
        m.metadata_props.add(key=k, value=v)
    onnx.checker.check_model(m, full_check=True)
    onnx.save(m, a.out)
    sess = X.session(a.out)
    xs, _, _ = load_windows(a.val) if a.val else (torch.randn(8, LOOKBACK, POSE_DIM) * 0.1, None, None)
    xs = xs[:: max(1, len(xs) // 8)][:8]
    d, goldens = 0.0, []
    for x in xs:
        with torch.no_grad():
            want = net(x[None]).numpy()
        got = sess.run(None, {"poses": x[None].numpy()})[0]
        d = max(d, float(np.abs(got - want).max()))
        goldens.append((x[None].numpy(), want))
    print(f"wrote {a.out} ({os.path.getsize(a.out) / 2 ** 20:.2f} MB); onnxruntime vs PyTorch max |d| {d:.2e}")
    if d > 1e-5:
        raise SystemExit("onnxruntime and PyTorch disagree")
    if a.golden:
        os.makedirs(a.golden, exist_ok=True)
        for k, (x, y) in enumerate(goldens[:a.golden_count]):
            np.save(os.path.join(a.golden, f"sample{k}_poses.npy"), x)
            np.save(os.path.join(a.golden, f"sample{k}_pose.npy"), y)
        print(f"golden pairs in {a.golden}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("predict")
    p.add_argument("--ckpt", required=True)
    p.add_argument("--data", nargs="+", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--threads", type=int, default=2)
    t = sub.add_parser("train")
    t.add_argument("--train", nargs="+", required=True)
    t.add_argument("--val", nargs="+", required=True)
    t.add_argument("--out", required=True)
    t.add_argument("--hidden", type=int, default=256)
    t.add_argument("--layers", type=int, default=2)
    t.add_argument("--lr", type=float, default=1e-3)
    t.add_argument("--dropout", type=float, default=0.2, help="between the LSTM layers")
    t.add_argument("--weight-decay", type=float, default=1e-2)
    t.add_argument("--rot-aug", type=int, default=1, help="random rotation about z per window (0/1)")
    t.add_argument("--batch", type=int, default=64)
    t.add_argument("--epochs", type=int, default=60)
    t.add_argument("--minutes", type=float, default=10)
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--threads", type=int, default=2)
    e = sub.add_parser("export")
    e.add_argument("--ckpt", required=True)
    e.add_argument("--out", required=True)
    e.add_argument("--val", nargs="*", default=[], help="prediction files for the check and golden pairs")
    e.add_argument("--golden", help="folder for golden pairs")
    e.add_argument("--golden-count", type=int, default=2)
    a = ap.parse_args(argv)
    {"predict": cmd_predict, "train": cmd_train, "export": cmd_export}[a.cmd](a)


if __name__ == "__main__":
    main()
