"""Narrow a trained rt model's decoder at 32^3 (its `c32` channels) by dropping whole channels,
to start a cheaper model from a trained one instead of from scratch.

    python onnx/train/prune.py --ckpt onnx/train/checkpoints/rt-x4-best.pt --c32 3 \
        --val out/synth/validation --out onnx/train/runs/rt-x4-c3-init.pt

Why: the 180-degree pose test-time augmentation (export.py --tta) runs the encoder twice, and x4
then exceeds the 0.5 G multiply-add budget by 23 M; one of x4's four 32^3 channels costs 34 M
(its 8 up-sampling filters, the 3^3 conv at 32^3, the head's input). Channels are dropped one
at a time, each time the one whose removal raises the validation volume MSE least; the result
is a train.py checkpoint (model only, `args.c32` set) to fine-tune with `--init-all`.
"""
import argparse
import copy

import torch

import data
import model as M
import train as T


def drop_channel(net, k):
    """A copy of `net` without channel k at 32^3 (the up32 shuffle group k, d32's k, the head's input k)."""
    c = net.c32
    new = M.RtAE(net.scale, True, net.enc_res, net.tta, c32=c - 1)
    sd, keep = net.state_dict(), [i for i in range(c) if i != k]
    group = [i * 8 + j for i in keep for j in range(8)]  # Shuffle3d: channel c*8 + offset
    out = {}
    for name, v in new.state_dict().items():
        w = sd[name]
        if name.startswith("up32."):  # conv (c*8, 16, ...) and its BatchNorm (c*8)
            w = w[group] if w.dim() >= 1 and w.shape[0] == c * 8 else w
        elif name.startswith("d32.0.weight"):
            w = w[keep][:, keep]
        elif name.startswith("d32.1."):
            w = w[keep] if w.dim() == 1 and w.shape[0] == c else w
        elif name == "head.0.0.weight" or name == "head.weight":
            w = w[:, keep]
        out[name] = w
    new.load_state_dict(out)
    return new


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ckpt", required=True)
    ap.add_argument("--c32", type=int, required=True, help="channels at 32^3 to keep")
    ap.add_argument("--val", nargs="+", required=True)
    ap.add_argument("--samples", type=int, default=128)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    torch.set_num_threads(2)
    ck = torch.load(a.ckpt, map_location="cpu", weights_only=False)
    net = M.from_args(ck["args"])
    net.load_state_dict(ck["model"])
    net.eval()
    ds = data.SynthSet(a.val, 32 * net.scale, 1, limit=a.samples)
    mpjpe, vmse, _ = T.validate(net, ds, "full", 8)
    print(f"{a.ckpt}: c32 {net.c32}, validation {mpjpe:.2f} mm, volume MSE {vmse:.6f}", flush=True)
    while net.c32 > a.c32:
        trials = []
        for k in range(net.c32):
            cand = drop_channel(net, k).eval()
            trials.append((T.validate(cand, ds, "full", 8)[:2], k, cand))
            print(f"  without channel {k}: {trials[-1][0][0]:.2f} mm, volume MSE {trials[-1][0][1]:.6f}", flush=True)
        (mpjpe, vmse), k, net = min(trials, key=lambda t: t[0][1])
        print(f"dropped channel {k}: c32 {net.c32}, volume MSE {vmse:.6f}", flush=True)
    args = copy.deepcopy(ck["args"])
    args["c32"] = net.c32
    torch.save({"model": net.state_dict(), "args": args, "edge_m": ck["edge_m"],
                "training_data": ck["training_data"], "pruned_from": a.ckpt}, a.out)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
