"""pvhpose-synth data sets as a torch Dataset.

Reads the shard layout of synth/src/shard.rs with numpy (memory-mapped), decodes the sparse
truth at the requested resolution, normalises the pose and augments by rotation about the
vertical (z) axis.

Frames and layouts (as written by `pvhpose synth`):
- volumes are `[z][y][x]`; voxel (x, y, z) has its centre at `((i + 0.5) / N * 2 - 1) * edge / 2`
  metres in the box frame, so a box-frame point divided by half the box edge is exactly the
  `grid_sample` coordinate (align_corners=False) of that point;
- joints are metres in the box frame (origin at the box centre, z up). The pose target is
  `joints / (edge_m / 2)`, in about [-1, 1]: `POSE_SCALE = edge_m / 2` metres per unit, stored in
  each exported model's metadata. A small person's box is smaller (`box_edge.npy`, written since
  the data engine boxes people as the engine does, `pvhpose::zoom`): the input and truth fill
  that box, and the target is `joints / (edge_m / 2 * box_edge / edge_m)`, the pose the network
  must give for the engine to scale it back (older shards, without the file: `edge_m`).

Augmentation (training only), the same rotation applied to input, truth and joints:
- `rot90`: a random multiple of 90 degrees about z. It permutes voxels, so it is exact.
- `small_angle_deg=a`: an extra uniform angle in [-a, a], applied by trilinear resampling
  (`grid_sample`) of both volumes. Resampling blurs the input slightly and is slower, so it is
  off by default; the generator already draws a random yaw per sample, so rot90 alone mainly
  decorrelates the body's heading from the rig's camera layout.

Target `native` (the paper's q): the volume target is the native PVH the data engine wrote
(`pvhpose synth --native 64`), the hull of the same views built at the output resolution, instead
of the body's occupancy. It must be present at exactly the output resolution.

Truth at a resolution the data set lacks: if a finer truth is present (e.g. 64^3 for a 32^3
target) it is decoded and average-pooled to the target; `pvhpose synth --truth 32` writes 32^3
directly.
"""
import json
import os
import re

import numpy as np
import torch
import torch.nn.functional as F
from torch.utils.data import Dataset

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
INPUT_RES = 32


def joint_names():
    """The 26 joint names in order, from `JOINTS` in sdk/src/skeleton.rs."""
    with open(os.path.join(REPO, "sdk", "src", "skeleton.rs")) as f:
        src = f.read()
    block = re.search(r"pub const JOINTS: \[&str; NUM_JOINTS\] = \[(.*?)\];", src, re.S).group(1)
    names = re.findall(r'"([a-z_]+)"', block)
    assert len(names) == 26, names
    return names


def rotate_z(joints, angle):
    """Rotate (..., 3) points about z by `angle` radians (x towards y)."""
    c, s = np.cos(angle), np.sin(angle)
    r = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]], np.float32)
    return joints @ r.T


def rot90_volume(vol, k):
    """Rotate a `[z][y][x]` volume by k * 90 degrees about z, the same sense as `rotate_z`."""
    return np.ascontiguousarray(np.rot90(vol, k, axes=(2, 1)))


def resample_rotate(vol, angle):
    """Rotate a `[z][y][x]` volume by `angle` radians about z, trilinear resampling."""
    c, s = np.cos(angle), np.sin(angle)
    # grid_sample maps each output point q to the input point R^-1 q; coordinates are (x, y, z).
    theta = torch.tensor([[[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0]]], dtype=torch.float32)
    v = torch.from_numpy(vol)[None, None]
    grid = F.affine_grid(theta, list(v.shape), align_corners=False)
    return F.grid_sample(v, grid, mode="bilinear", padding_mode="zeros", align_corners=False)[0, 0].numpy()


def upsample_tricubic(vol, n):
    """Tricubic (separable cubic convolution, torch's bicubic kernel) up-sampling by n: the
    paper's preprocessing of its network input, and the baseline for volume MSE."""
    if n == 1:
        return vol
    x = torch.from_numpy(np.ascontiguousarray(vol))[None]  # (1, D, H, W): bicubic over H, W
    x = F.interpolate(x, scale_factor=n, mode="bicubic", align_corners=False)
    d, h, w = x.shape[1:]
    x = x.reshape(1, d, h * w).permute(0, 2, 1)[..., None]  # (1, H*W, D, 1): bicubic over D
    x = F.interpolate(x, size=(d * n, 1), mode="bicubic", align_corners=False)
    return x[..., 0].permute(0, 2, 1).reshape(d * n, h, w).clamp(0, 1).numpy()


class SynthSet(Dataset):
    """Samples of one or more pvhpose-synth folders.

    Item: `(input (1, Ni, Ni, Ni), truth (1, No, No, No) or empty, pose (78,))`, float32, where
    `Ni = 32 * input_scale` (the paper profile reads a tricubic up-sampled input) and
    `No = out_res` (None: no truth, for encoder pre-training).
    """

    def __init__(self, roots, out_res=None, input_scale=1, rot90=False, small_angle_deg=0.0,
                 seed=0, limit=None, target="truth", size_cue=False):
        if target not in ("truth", "native"):
            raise ValueError(f"target {target!r}: expected 'truth' or 'native'")
        self.out_res, self.input_scale, self.target = out_res, input_scale, target
        self.size_cue = size_cue
        self.rot90, self.small_angle = rot90, np.radians(small_angle_deg)
        self.seed, self.epoch = seed, 0
        self.manifests, self.shards, self.index = [], [], []
        for root in roots:
            with open(os.path.join(root, "manifest.json")) as f:
                m = json.load(f)
            if m.get("format") != "pvhpose-synth" or m.get("version") != 1:
                raise ValueError(f"{root}: not a pvhpose-synth version 1 data set")
            if m["input_res"] != INPUT_RES:
                raise ValueError(f"{root}: input_res {m['input_res']}, expected {INPUT_RES}")
            if self.manifests and m["edge_m"] != self.manifests[0]["edge_m"]:
                raise ValueError(f"{root}: box edge {m['edge_m']} differs from the first data set's")
            if out_res is not None and target == "truth" and not any(r % out_res == 0 for r in m["truth_res"]):
                raise ValueError(f"{root}: truth {m['truth_res']} cannot give {out_res}^3")
            if out_res is not None and target == "native" and out_res not in m.get("native_res", []):
                raise ValueError(f"{root}: native PVH {m.get('native_res', [])} lacks {out_res}^3 "
                                 f"(pvhpose synth --native {out_res})")
            m["root"] = os.path.abspath(root)
            self.manifests.append(m)
            for name in m["shards"]:
                d = os.path.join(root, name)
                shard = {f[:-4]: np.load(os.path.join(d, f), mmap_mode="r")
                         for f in os.listdir(d) if f.endswith(".npy")}
                self.index += [(len(self.shards), i) for i in range(len(shard["input"]))]
                self.shards.append((shard, [out_res] if target == "native" else m["truth_res"]))
        if limit is not None:
            self.index = self.index[:limit]
        self.edge_m = self.manifests[0]["edge_m"]
        self.pose_scale = self.edge_m / 2

    def __len__(self):
        return len(self.index)

    def set_epoch(self, epoch):
        """Augmentation draws depend on (seed, epoch, item) only: reproducible and resumable."""
        self.epoch = epoch

    def truth(self, shard, res_list, i):
        src = min(r for r in res_list if r % self.out_res == 0)
        key = f"{self.target}{src}"
        o, ix, v = shard[f"{key}_offsets"], shard[f"{key}_index"], shard[f"{key}_value"]
        vol = np.zeros(src ** 3, np.float32)
        vol[ix[o[i]:o[i + 1]]] = v[o[i]:o[i + 1]] / np.float32(255)
        f = src // self.out_res
        n = self.out_res
        return vol.reshape(n, f, n, f, n, f).mean(axis=(1, 3, 5)) if f > 1 else vol.reshape(n, n, n)

    def zoom(self, shard, i):
        """Sample `i`'s box edge over the data set's: 1 but for a small person's box."""
        return float(shard["box_edge"][i]) / self.edge_m if "box_edge" in shard else 1.0

    def zooms(self):
        """Every sample's box factor, in the data set's order."""
        return np.array([self.zoom(self.shards[s][0], i) for s, i in self.index], np.float64)

    def __getitem__(self, item):
        s, i = self.index[item]
        shard, res_list = self.shards[s]
        inp = shard["input"][i].astype(np.float32) / 255
        truth = self.truth(shard, res_list, i) if self.out_res else None
        joints = np.array(shard["joints"][i], np.float32)
        rng = np.random.default_rng((self.seed, self.epoch, item))
        k = int(rng.integers(4)) if self.rot90 else 0
        a = rng.uniform(-self.small_angle, self.small_angle) if self.small_angle > 0 else 0.0
        if k:
            inp = rot90_volume(inp, k)
            truth = rot90_volume(truth, k) if truth is not None else None
        if a:
            inp = resample_rotate(inp, a)
            truth = resample_rotate(truth, a) if truth is not None else None
        if k or a:
            joints = rotate_z(joints, k * np.pi / 2 + a)
        inp = upsample_tricubic(inp, self.input_scale)
        truth = torch.from_numpy(truth)[None] if truth is not None else torch.zeros(0)
        zoom = self.zoom(shard, i)
        pose = torch.from_numpy(joints.reshape(-1) / np.float32(self.pose_scale * zoom))
        inp = torch.from_numpy(np.ascontiguousarray(inp))[None]
        if self.size_cue:  # the trial's second channel (model.RtAE's size_cue)
            inp = torch.cat([inp, torch.full_like(inp, float(np.log(zoom)))])
        return inp, truth, pose

    def provenance(self):
        """What the model was trained on, for the export metadata."""
        return [{"path": m["root"], "split": m["split"], "seed": m["seed"], "samples": m["samples"],
                 "rig": m["rig"]["preset"], "generator": m["generator"]} for m in self.manifests]
