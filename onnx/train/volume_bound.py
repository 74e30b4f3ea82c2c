"""How far a perfect low-resolution input gets by tricubic up-sampling: the model card's
reference for the volume target.

    python onnx/train/volume_bound.py --data out/synth/test-unseen

For every --every-th sample of a written split, prints the mean volume MSE against the truth
at 64^3 and 128^3 of (a) tricubic up-sampling of the input PVH (the paper's baseline) and
(b) tricubic up-sampling of the *true* 32^3 occupancy (the truth pooled to the input grid).
(b) is what perfect knowledge of the body at the network's input resolution gives without
learning; the ratio a / b says how much of the baseline's error is the PVH's own.
"""
import argparse

import numpy as np
import torch

import data


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", required=True)
    ap.add_argument("--every", type=int, default=20, help="use every N-th sample at 64^3 (2N at 128^3)")
    a = ap.parse_args()
    torch.set_num_threads(1)
    ds32 = data.SynthSet([a.data], out_res=32)
    for res, step in ((64, a.every), (128, 2 * a.every)):
        ds = data.SynthSet([a.data], out_res=res)
        n = res // 32
        pvh, true = [], []
        for i in range(0, len(ds), step):
            x, t, _ = ds[i]
            t32 = ds32[i][1][0].numpy()
            x, t = x[0].numpy(), t[0].numpy()
            pvh.append(np.mean((data.upsample_tricubic(x, n) - t) ** 2))
            true.append(np.mean((data.upsample_tricubic(t32, n) - t) ** 2))
        print(f"{res}^3, {len(pvh)} samples: MSE x1e-3 tricubic(PVH) {np.mean(pvh) * 1e3:.3f}, "
              f"tricubic(true 32^3 occupancy) {np.mean(true) * 1e3:.3f}, ratio {np.mean(pvh) / np.mean(true):.2f}")


if __name__ == "__main__":
    main()
