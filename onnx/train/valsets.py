"""Per data set, in PyTorch: MPJPE (mm) of train.py checkpoints on the data sets' own boxes, and
the mean pose bias (the pelvis's height error, and the mean over joints of the length of each
joint's mean pelvis-relative error): how far a model's proportions are off, set by set.

    python valsets.py --ckpt runs/A/best.pt runs/B/best.pt --val out/synth/val-native out/synth/val-kidsz
"""
import argparse

import numpy as np
import torch

import data
import eval_bias
import model as M


def score(net, root, size_cue):
    """MPJPE, the pelvis's height error and the pose bias (mm) of `net` on the data set `root`."""
    ds = data.SynthSet([root], 32, size_cue=size_cue)
    truth, pred = [], []
    with torch.no_grad():
        for i in range(len(ds)):
            x, _, p = ds[i]
            s, j = ds.index[i]
            unit = ds.pose_scale * ds.zoom(ds.shards[s][0], j)
            pred.append(net.encode(x[None])[0].numpy().reshape(26, 3) * unit)
            truth.append(p.numpy().reshape(26, 3) * unit)
    mpjpe, pelvis, pose = eval_bias.bias(np.array(truth), np.array(pred))
    return mpjpe, pelvis[2], pose


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ckpt", nargs="+", required=True)
    ap.add_argument("--val", nargs="+", required=True)
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args(argv)
    torch.set_num_threads(a.threads)
    for ck in a.ckpt:
        c = torch.load(ck, map_location="cpu", weights_only=False)
        net = M.from_args(c["args"])
        net.load_state_dict(c["model"])
        net.eval()
        cue = bool(c["args"].get("size_cue"))
        for root in a.val:
            e, z, r = score(net, root, cue)
            print(f"{ck}  {root}: {e:.2f} mm, pelvis height bias {z:+.1f} mm, pose bias {r:.1f} mm", flush=True)


if __name__ == "__main__":
    main()
