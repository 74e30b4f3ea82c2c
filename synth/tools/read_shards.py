"""Read pvhpose-synth data sets with numpy alone.

    from read_shards import DataSet
    ds = DataSet("out/synth/train")
    for inp, truth, joints in ds.samples(truth_res=64):
        ...  # inp (32, 32, 32) float32, truth (64, 64, 64) float32, joints (26, 3) metres

Run as a script to check a data set: `python3 synth/tools/read_shards.py DIR`.
The layout is documented in synth/src/shard.rs.
"""
import json
import os
import sys

import numpy as np


class DataSet:
    def __init__(self, root):
        self.root = root
        with open(os.path.join(root, "manifest.json")) as f:
            self.manifest = json.load(f)
        if self.manifest.get("format") != "pvhpose-synth" or self.manifest.get("version") != 1:
            raise ValueError(f"{root}: not a pvhpose-synth version 1 data set")

    def shard_dirs(self):
        return [os.path.join(self.root, s) for s in self.manifest["shards"]]

    @staticmethod
    def truth(shard, res, i):
        """Sample i's truth volume at res^3 from a loaded shard dict."""
        o, ix, v = shard[f"truth{res}_offsets"], shard[f"truth{res}_index"], shard[f"truth{res}_value"]
        vol = np.zeros(res ** 3, np.float32)
        vol[ix[o[i]:o[i + 1]]] = v[o[i]:o[i + 1]] / 255.0
        return vol.reshape(res, res, res)

    def load_shard(self, d):
        return {f[:-4]: np.load(os.path.join(d, f)) for f in os.listdir(d) if f.endswith(".npy")}

    def samples(self, truth_res=64):
        for d in self.shard_dirs():
            s = self.load_shard(d)
            for i in range(len(s["input"])):
                yield s["input"][i].astype(np.float32) / 255.0, self.truth(s, truth_res, i), s["joints"][i]


def check(root):
    ds = DataSet(root)
    m = ds.manifest
    n = outside = 0
    half = m["edge_m"] / 2
    for d in ds.shard_dirs():
        s = ds.load_shard(d)
        k = len(s["input"])
        assert s["input"].shape[1:] == (m["input_res"],) * 3, s["input"].shape
        assert s["joints"].shape == (k, 26, 3)
        outside += int(np.sum(np.abs(s["joints"]).max(axis=(1, 2)) >= half))
        for res in m["truth_res"]:
            assert len(s[f"truth{res}_offsets"]) == k + 1
        n += k
    assert n == m["samples"], (n, m["samples"])
    print(
        f"{root}: {n} samples in {len(m['shards'])} shards, split {m['split']}, "
        f"rig {m['rig']['preset']}; {outside} with a joint outside the box: ok"
    )


if __name__ == "__main__":
    for root in sys.argv[1:]:
        check(root)
