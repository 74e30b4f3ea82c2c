"""Export a trained checkpoint to a self-describing ONNX file and check it.

    python onnx/train/export.py --ckpt onnx/train/runs/rt-x2/best.pt --out onnx/pvhpose-x2.onnx \
        --val out/synth/validation

- torch.onnx.export with the TorchScript exporter (dynamo=False), opset 17, batch 1, no symbolic
  dimensions, one file (no external data), BatchNorm folded into the convs first;
- onnx.checker (full check) must pass; metadata_props (keys `pvhpose.*`) describe the model;
- onnxruntime (2 threads) is compared with PyTorch on real samples from --val (max abs diff) and
  timed; a few golden input/output pairs are written as .npy to --golden (default: `golden/`
  next to the checkpoint): `sampleK_input.npy` (1, C, 32, 32, 32; C = 2 with the size cue), `sampleK_pose.npy` (1, 78),
  `sampleK_volume.npy` (1, 1, N, N, N), all float32, outputs from PyTorch.

Graph only (to count multiply-adds of a model too big to store, e.g. the paper profile):
`--profile paper --scale 2 --untrained --no-weights` exports the weights as graph inputs.
"""
import argparse
import copy
import json
import os
import subprocess
import time
import warnings

import numpy as np
import onnx
import onnxruntime as ort
import torch

import data
import model as M

OPSET = 17
FORMAT_VERSION = "1"


def git_commit():
    """HEAD, with `-dirty` when onnx/train differs from it (the training code is not pinned)."""
    def git(*args):
        return subprocess.run(["git", *args], cwd=data.REPO, capture_output=True, text=True,
                              check=True).stdout.strip()
    try:
        return git("rev-parse", "HEAD") + ("-dirty" if git("status", "--porcelain", "--", "onnx/train") else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


TTA_NOTE = ("rot180z: pose = mean of the encoder on the PVH and on the PVH turned 180 degrees about z "
            "(that pose turned back); the decoder reads the mean")


NATIVE_NOTE = ("native PVH: the volume was trained towards the hull of the same views built at the output "
               "resolution (the paper's q), not the body's occupancy")


SIZE_CUE = "ln_box_factor"


def metadata(profile, scale, edge_m, training_data, stage, tta=False, target="truth", size_cue=False):
    out_res = 32 * scale
    channels = 2 if size_cue else 1
    return {
        **({"pvhpose.tta": TTA_NOTE} if tta else {}),
        # the engine fills channel 1 with ln(the box's edge / edge_m) (model.RtAE's size cue)
        **({"pvhpose.size_cue": SIZE_CUE} if size_cue else {}),
        **({"pvhpose.volume_target": NATIVE_NOTE} if target == "native" else {}),
        "pvhpose.format_version": FORMAT_VERSION,
        "pvhpose.profile": profile,
        "pvhpose.stage": stage,
        "pvhpose.scale": str(scale),
        "pvhpose.input_name": "pvh",
        "pvhpose.input_res": str(32 * M.input_scale(profile, scale)),
        "pvhpose.input_layout": f"(1, {channels}, N, N, N) float32 [z][y][x], occupancy in [0, 1]"
                                + ("; the 32^3 PVH tricubic up-sampled" if profile == "paper" else "")
                                + ("; channel 1: ln(box edge / edge_m) in every voxel" if size_cue else ""),
        "pvhpose.output_res": str(out_res),
        "pvhpose.volume_output": f"volume: (1, 1, {out_res}, {out_res}, {out_res}) float32 [z][y][x], occupancy in [0, 1]",
        "pvhpose.pose_output": "pose: (1, 78) float32, joint-major (x, y, z) in the box frame (origin at the box centre, z up), divided by pose_scale_m",
        "pvhpose.pose_scale_m": repr(edge_m / 2),
        "pvhpose.edge_m": repr(edge_m),
        "pvhpose.joints": ",".join(data.joint_names()),
        "pvhpose.training_data": json.dumps(training_data),
        "pvhpose.git_commit": git_commit(),
        "pvhpose.opset": str(OPSET),
    }


def export_onnx(net, path, meta, weights=True):
    """Export `net` (eval mode, BatchNorm folded) at batch 1 and stamp the metadata."""
    net = M.fold_bn(copy.deepcopy(net).eval())
    n = 32 * M.input_scale(meta["pvhpose.profile"], int(meta["pvhpose.scale"]))
    x = torch.zeros(1, 2 if "pvhpose.size_cue" in meta else 1, n, n, n)
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore", torch.jit.TracerWarning)  # the shapes are fixed on purpose
        warnings.simplefilter("ignore", DeprecationWarning)  # the TorchScript exporter: see the README
        torch.onnx.export(net, (x,), path, input_names=["pvh"], output_names=["pose", "volume"],
                          opset_version=OPSET, dynamo=False, external_data=False,
                          export_params=weights)
    m = onnx.load(path)
    for k, v in meta.items():
        m.metadata_props.add(key=k, value=v)
    onnx.checker.check_model(m, full_check=True)
    bad = [nd.op_type for nd in m.graph.node if nd.op_type in ("Shape", "ConvTranspose")]
    if bad and meta["pvhpose.profile"] == "rt":
        raise RuntimeError(f"{path}: unexpected {sorted(set(bad))} in an rt graph")
    onnx.save(m, path)


def session(path, threads=2):
    so = ort.SessionOptions()
    so.intra_op_num_threads = threads
    so.inter_op_num_threads = 1
    return ort.InferenceSession(path, so, providers=["CPUExecutionProvider"])


def verify(net, path, inputs, runs=20):
    """Max abs differences (pose, volume) of onnxruntime vs PyTorch over `inputs`, PyTorch's
    outputs (the reference the SDK's parity tests compare with), and the median onnxruntime
    time per frame in ms (2 threads)."""
    sess = session(path)
    net = net.eval()
    dp = dv = 0.0
    outs = []
    for x in inputs:
        with torch.no_grad():
            p, v = net(torch.from_numpy(x))
        op, ov = sess.run(None, {"pvh": x})
        dp = max(dp, float(np.abs(op - p.numpy()).max()))
        dv = max(dv, float(np.abs(ov - v.numpy()).max()))
        outs.append((p.numpy(), v.numpy()))
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        sess.run(None, {"pvh": inputs[0]})
        times.append(time.perf_counter() - t)
    return dp, dv, outs, 1000 * float(np.median(times))


def write_golden(folder, inputs, outs):
    os.makedirs(folder, exist_ok=True)
    for k, (x, (p, v)) in enumerate(zip(inputs, outs)):
        np.save(os.path.join(folder, f"sample{k}_input.npy"), x)
        np.save(os.path.join(folder, f"sample{k}_pose.npy"), p)
        np.save(os.path.join(folder, f"sample{k}_volume.npy"), v)


def load_checkpoint(path):
    ck = torch.load(path, map_location="cpu", weights_only=False)
    a = ck["args"]
    net = M.from_args(a)
    net.load_state_dict(ck["model"])
    return net, ck


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ckpt", help="checkpoint written by train.py")
    ap.add_argument("--untrained", action="store_true", help="random weights (with --profile/--scale)")
    ap.add_argument("--profile", default="rt", choices=["rt", "paper"])
    ap.add_argument("--scale", type=int, default=1, choices=[1, 2, 4])
    ap.add_argument("--no-weights", action="store_true", help="graph only: weights become inputs")
    ap.add_argument("--out", required=True, help=".onnx file to write")
    ap.add_argument("--val", nargs="*", default=[], help="data set(s) for verification and golden pairs")
    ap.add_argument("--samples", type=int, default=4, help="verification samples")
    ap.add_argument("--golden", help="folder for golden pairs (default: golden/ next to --ckpt)")
    ap.add_argument("--golden-count", type=int, default=2)
    ap.add_argument("--tta", action="store_true", help="rt: export with the 180-degree test-time augmentation "
                    "of the pose (two encoder passes, see model.RtAE)")
    a = ap.parse_args(argv)
    torch.set_num_threads(2)
    if a.ckpt:
        net, ck = load_checkpoint(a.ckpt)
        profile, scale, stage = ck["args"]["profile"], ck["args"]["scale"], ck["args"]["stage"]
        edge_m, training = ck["edge_m"], ck["training_data"]
        target = ck["args"].get("target", "truth")
    elif a.untrained:
        torch.manual_seed(0)
        if a.no_weights:  # uninitialised memory, no init cost: the paper's x2 FC has 1 G weights
            with torch.device("meta"):
                net = M.build(a.profile, a.scale)
            net = net.to_empty(device="cpu")
        else:
            net = M.build(a.profile, a.scale)
        profile, scale, stage = a.profile, a.scale, "untrained"
        edge_m, training, target = 2.2, [], "truth"
    else:
        ap.error("give --ckpt or --untrained")
    if a.tta:
        if profile != "rt":
            ap.error("--tta is for the rt profile")
        net.tta = True
    tta = bool(getattr(net, "tta", False))  # also a checkpoint trained with train.py --tta
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    cue = bool(getattr(net, "size_cue", False))
    export_onnx(net, a.out, metadata(profile, scale, edge_m, training, stage, tta, target, cue),
                weights=not a.no_weights)
    print(f"wrote {a.out} ({os.path.getsize(a.out) / 2 ** 20:.1f} MB)")
    if a.no_weights:
        return
    n = 32 * M.input_scale(profile, scale)
    if a.val:
        ds = data.SynthSet(a.val, input_scale=M.input_scale(profile, scale), limit=a.samples, size_cue=cue)
        inputs = [ds[i][0][None].numpy() for i in range(len(ds))]
    else:
        rng = np.random.default_rng(0)
        inputs = [rng.random((1, 2 if cue else 1, n, n, n), np.float32) for _ in range(a.samples)]
    dp, dv, outs, ms = verify(net, a.out, inputs)
    print(f"onnxruntime vs PyTorch on {len(inputs)} {'real' if a.val else 'random'} inputs: "
          f"max |d pose| {dp:.2e}, max |d volume| {dv:.2e}; onnxruntime {ms:.1f} ms/frame (2 threads)")
    if dp > 1e-4 or dv > 1e-4:
        raise SystemExit("onnxruntime and PyTorch disagree")
    if a.val:
        golden = a.golden or os.path.join(os.path.dirname(os.path.abspath(a.ckpt or a.out)), "golden")
        write_golden(golden, inputs[:a.golden_count], outs[:a.golden_count])
        print(f"golden pairs in {golden}")


if __name__ == "__main__":
    main()
