"""Train the dual-loss autoencoder on pvhpose-synth data sets.

    # 1. the encoder alone, as pose regression (the rt encoder is the same for x1, x2 and x4)
    python onnx/train/train.py --profile rt --stage encoder --data D1 [D2 ...] --val V \
        --out onnx/train/runs/rt-encoder --minutes 60
    # 2. the full model, initialised from it
    python onnx/train/train.py --profile rt --scale 2 --stage full --init onnx/train/runs/rt-encoder/best.pt \
        --data D1 [D2 ...] --val V --out onnx/train/runs/rt-x2 --minutes 240
    # continue a run (after SIGTERM/SIGINT, a crash or on another machine)
    python onnx/train/train.py --resume --out onnx/train/runs/rt-x2 --minutes 240

Loss: encoder stage `MSE(pose)`; full stage `MSE(volume) + lambda * MSE(pose)`, both means, pose
normalised by half the box edge (data.py). `--mirror W` adds W times a hinge that knows the
left/right ambiguity (`mirror_hinge`): each pose must be nearer its truth than the truth with
left and right exchanged, by a margin. Writes to --out: `last.pt` (every --ckpt-minutes and
on exit), `best.pt` (lowest validation MPJPE, or volume MSE with --best vol), `log.csv` (step, time, losses, validation).
"""
import argparse
import copy
import csv
import json
import os
import signal
import time

import numpy as np
import torch
import torch.nn.functional as F

import data
import model as M

LOG = ["step", "time_s", "epoch", "loss", "pose_mse", "vol_mse", "mirror", "val_mpjpe_mm", "val_vol_mse", "val_swapped"]

# MIRROR[j]: the joint on the other side of the body (j itself on the midline), by name.
_NAMES = data.joint_names()
MIRROR = [_NAMES.index({"l_": "r_", "r_": "l_"}.get(n[:2], n[:2]) + n[2:]) for n in _NAMES]
SIDED = [j for j in range(len(_NAMES)) if MIRROR[j] != j]


def joint_dist(a, b):
    """Mean Euclidean distance over the sided joints of (B, 78) poses, per sample."""
    a, b = a.reshape(len(a), -1, 3)[:, SIDED], b.reshape(len(b), -1, 3)[:, SIDED]
    return (a - b).norm(dim=-1).mean(dim=1)


def swap_sides(p):
    """(B, 78) poses with left and right labels exchanged, positions kept (pvhpose::facing)."""
    return p.reshape(len(p), -1, 3)[:, MIRROR].reshape(len(p), -1)


def mirror_hinge(q, p, margin):
    """The mirror ambiguity, as a loss: MSE alone, unsure which way the person faces, is
    minimised by the average of the two labellings (limbs drawn to the midline); this asks
    each predicted pose `q` to be nearer its truth `p` than `p` with its sides swapped, by
    `margin` times the distance between the two labellings. Zero for a pose read the right
    way round; mean over the batch."""
    swapped = swap_sides(p)
    gap = joint_dist(p, swapped)
    return F.relu(joint_dist(q, p) - joint_dist(q, swapped) + margin * gap).mean()


def parse(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--profile", default="rt", choices=["rt", "paper"])
    ap.add_argument("--scale", type=int, default=1, choices=[1, 2, 4])
    ap.add_argument("--stage", default="full", choices=["encoder", "full"])
    ap.add_argument("--enc-res", type=int, default=0, help="rt: residual blocks added to the encoder (1 at 8^3, "
                    "the rest at 4^3; identity at start, so --init from a plain encoder keeps its function)")
    ap.add_argument("--c32", type=int, help="rt: decoder channels at 32^3 (default 8 / 6 / 4 for x1 / x2 / x4)")
    ap.add_argument("--head", default="fc", choices=["fc", "heat"], help="rt: the pose head, the paper's "
                    "fully-connected bottleneck or per-joint 3D heatmaps with a soft-argmax (model.py)")
    ap.add_argument("--fresh", nargs="+", default=[], help="with --init-all: sub-modules (e.g. pose) left at "
                    "their random initialisation, to compare heads from the same start")
    ap.add_argument("--norm", default="bn", choices=["bn", "none"], help="rt: BatchNorm (folded at export) or none")
    ap.add_argument("--data", nargs="+", help="training data set folder(s)")
    ap.add_argument("--val", nargs="+", help="validation data set folder(s)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--init", help="encoder-stage checkpoint to initialise the encoder from (after --init-all, "
                    "so the two together give a trained decoder a newer encoder)")
    ap.add_argument("--init-all", help="checkpoint (e.g. a trained x1) to initialise every layer whose name "
                    "and shape match from: encoder, bottleneck and the decoder up to 16^3 are shared by x1/x2/x4")
    ap.add_argument("--resume", action="store_true", help="continue from --out/last.pt")
    ap.add_argument("--minutes", type=float, default=10, help="wall-clock budget of this run")
    ap.add_argument("--steps", type=int, help="stop after this many steps in total")
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--optimizer", default="adam", choices=["adam", "adadelta"])
    ap.add_argument("--lr", type=float, help="default: 1e-3 (Adam), 1.0 (Adadelta)")
    ap.add_argument("--lam", type=float, default=1e-3, help="weight of MSE(pose) in the full stage")
    ap.add_argument("--cosine-steps", type=int, help="cosine learning-rate decay to --lr-floor x lr over this many "
                    "steps (then constant); default: constant learning rate")
    ap.add_argument("--lr-floor", type=float, default=0.05, help="final fraction of the learning rate")
    ap.add_argument("--ema", type=float, default=0.0, help="exponential moving average of the weights with this "
                    "decay per step (e.g. 0.999); validation, best.pt and export use the average (0: off)")
    ap.add_argument("--tta", action="store_true", help="rt: train the shipped function, the pose averaged over "
                    "the PVH and the PVH turned 180 degrees (export.py --tta), so that the two passes learn to "
                    "err apart; validation then measures the averaged pose")
    ap.add_argument("--target", default="truth", choices=["truth", "native"], help="full stage: the volume "
                    "target, the body's occupancy (truth) or the native PVH at the output resolution (native: the "
                    "paper's q, `pvhpose synth --native 64`)")
    ap.add_argument("--best", default="mpjpe", choices=["mpjpe", "vol"], help="what best.pt keeps: the lowest "
                    "validation MPJPE or the lowest validation volume MSE (against --target)")
    ap.add_argument("--mirror", type=float, default=0.0, help="weight of the mirror hinge (mirror_hinge) on "
                    "the pose, beside MSE(pose), in either stage (0: off)")
    ap.add_argument("--mirror-margin", type=float, default=0.25, help="the hinge's margin, a fraction of the "
                    "distance between a truth and its side-swapped copy")
    ap.add_argument("--size-cue", action="store_true", help="rt, fc head: the box factor's log as a second "
                    "input channel, shifting the pose head (model.RtAE; the engine's pvhpose.size_cue)")
    ap.add_argument("--cue-lr-mult", type=float, default=1.0, help="the size cue's two shifts learn at this "
                    "multiple of the learning rate (they start at zero, where the rest starts trained)")
    ap.add_argument("--rot90", type=int, default=1, help="random 90-degree rotations about z (0/1)")
    ap.add_argument("--small-angle-deg", type=float, default=0.0, help="extra resampled rotation")
    ap.add_argument("--val-samples", type=int, default=256)
    ap.add_argument("--val-minutes", type=float, default=5)
    ap.add_argument("--ckpt-minutes", type=float, default=5)
    ap.add_argument("--log-every", type=int, default=20)
    ap.add_argument("--limit", type=int, help="use only the first N training samples")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--threads", type=int, default=2)
    return ap.parse_args(argv)


def optimizer(params, a):
    if a.optimizer == "adam":
        return torch.optim.Adam(params, lr=a.lr or 1e-3)
    return torch.optim.Adadelta(params, lr=a.lr or 1.0)


def lr_at(a, step):
    """Learning rate at `step`: constant, or cosine-decayed over --cosine-steps (by step, so a
    resumed run follows the same schedule)."""
    base = a.lr or (1e-3 if a.optimizer == "adam" else 1.0)
    n = getattr(a, "cosine_steps", None)
    if not n:
        return base
    t = min(step / n, 1.0)
    floor = getattr(a, "lr_floor", 0.05)
    return base * (floor + (1 - floor) * 0.5 * (1 + np.cos(np.pi * t)))


def batches(ds, order, pos, size):
    """Collated batches of `ds` in `order`, starting at `pos`."""
    for s in range(pos, len(order) - size + 1, size):
        items = [ds[int(i)] for i in order[s:s + size]]
        yield s + size, [torch.stack(x) for x in zip(*items)]


def validate(net, ds, stage, batch):
    net.eval()
    errs, vmse, swapped = [], [], []
    with torch.no_grad():
        for _, (x, t, p) in batches(ds, np.arange(len(ds)), 0, batch):
            if stage == "encoder":
                q = net.encode(x)
            else:
                q, v = net(x)
                vmse.append(F.mse_loss(v, t).item())
            d = (q - p).reshape(len(p), -1, 3).norm(dim=-1).mean(dim=1)
            errs.append(d)
            ds_ = (q - swap_sides(p)).reshape(len(p), -1, 3).norm(dim=-1).mean(dim=1)
            swapped.append((ds_ < d).float())
    net.train()
    mpjpe = torch.cat(errs).mean().item() * ds.pose_scale * 1000
    return mpjpe, float(np.mean(vmse)) if vmse else float("nan"), torch.cat(swapped).mean().item()


def update_ema(ema, net, decay):
    """ema <- decay * ema + (1 - decay) * net, for the weights and BatchNorm's running statistics."""
    with torch.no_grad():
        for e, p in zip(ema.parameters(), net.parameters()):
            e.mul_(decay).add_(p, alpha=1 - decay)
        for e, b in zip(ema.buffers(), net.buffers()):
            if e.dtype.is_floating_point:
                e.mul_(decay).add_(b, alpha=1 - decay)
            else:
                e.copy_(b)


def save(path, state):
    tmp = path + ".tmp"
    torch.save(state, tmp)
    os.replace(tmp, path)


# The sub-modules the encoder stage trains and an encoder checkpoint initialises (rt and paper).
ENCODER_PARTS = ("encoder", "pose", "heat", "res8", "res4", "cue_hidden", "cue_pose")


def load_encoder(net, path):
    """Copy the encoder and pose layers (with the size cue's shifts) of a checkpoint into `net`."""
    src = torch.load(path, map_location="cpu", weights_only=False)["model"]
    own = net.state_dict()
    mine = [k for k in own if k.split(".")[0] in ENCODER_PARTS]
    keys = [k for k in mine if k in src and src[k].shape == own[k].shape]
    # Residual blocks this net adds to a plain encoder keep their identity initialisation, a
    # heatmap head its random one, a size cue its zero shifts.
    missing = [k for k in mine if k not in keys and not k.startswith(("res", "heat", "cue_"))]
    if missing:
        raise ValueError(f"{path}: no matching {missing[:3]}... for this model's encoder")
    net.load_state_dict({**own, **{k: src[k] for k in keys}})


def load_matching(net, path, fresh=()):
    """Copy every tensor of `path`'s model whose name and shape match `net`'s, except those of the
    sub-modules in `fresh`; returns how many."""
    src = torch.load(path, map_location="cpu", weights_only=False)["model"]
    own = net.state_dict()
    hit = {k: v for k, v in src.items() if k in own and own[k].shape == v.shape and k.split(".")[0] not in fresh}
    if not any(k.startswith("encoder.") for k in hit):
        raise ValueError(f"{path}: no encoder layer matches this model")
    net.load_state_dict({**own, **hit})
    return len(hit), len(own)


def main(argv=None):
    a = parse(argv)
    last = os.path.join(a.out, "last.pt")
    ck = None
    if a.resume:  # the run's own arguments, except the budget, (if given) the data paths and the schedule
        ck = torch.load(last, map_location="cpu", weights_only=False)
        saved = argparse.Namespace(**ck["args"])
        saved.resume, saved.minutes, saved.steps, saved.out = True, a.minutes, a.steps, a.out
        saved.data, saved.val = a.data or saved.data, a.val or saved.val
        if a.cosine_steps:  # a longer schedule for a run that stopped early on its budget
            saved.cosine_steps = a.cosine_steps
        a = saved
    if not a.data or not a.val:
        raise SystemExit("--data and --val are needed (or --resume with a checkpoint that has them)")
    if a.stage == "encoder" and getattr(a, "best", "mpjpe") == "vol":
        raise SystemExit("--best vol needs --stage full: the encoder stage has no volume to score")
    torch.set_num_threads(a.threads)
    torch.manual_seed(a.seed)
    os.makedirs(a.out, exist_ok=True)

    out_res = None if a.stage == "encoder" else 32 * a.scale
    n_in = M.input_scale(a.profile, a.scale)
    target = getattr(a, "target", "truth")
    cue = bool(getattr(a, "size_cue", False))
    train = data.SynthSet(a.data, out_res, n_in, bool(a.rot90), a.small_angle_deg, a.seed, a.limit, target, cue)
    val = data.SynthSet(a.val, out_res, n_in, limit=a.val_samples, target=target, size_cue=cue)
    if len(train) < a.batch or len(val) < a.batch:
        raise SystemExit(f"need at least --batch {a.batch} training and validation samples")
    net = M.from_args(vars(a))
    params = ([q for n, q in net.named_parameters() if n.split(".")[0] in ENCODER_PARTS]
              if a.stage == "encoder" else list(net.parameters()))
    mult = getattr(a, "cue_lr_mult", 1.0)
    cue_params = {id(q) for n, q in net.named_parameters() if n.startswith("cue_")}
    groups = [{"params": [q for q in params if id(q) not in cue_params], "mult": 1.0}]
    if any(id(q) in cue_params for q in params):
        groups.append({"params": [q for q in params if id(q) in cue_params], "mult": mult})
    opt = optimizer(groups, a)
    step, epoch, pos, elapsed, best = 0, 0, 0, 0.0, float("inf")
    if ck:
        net.load_state_dict(ck.get("raw_model", ck["model"]))
        opt.load_state_dict(ck["optimizer"])
        step, epoch, pos, elapsed, best = ck["step"], ck["epoch"], ck["pos"], ck["elapsed"], ck["best"]
    else:  # --init-all first, then --init: a trained full model with a newer encoder
        if getattr(a, "init_all", None):
            hit, total = load_matching(net, a.init_all, getattr(a, "fresh", ()))
            print(f"initialised {hit} of {total} tensors from {a.init_all}", flush=True)
        if a.init:
            load_encoder(net, a.init)
    ema = None
    if getattr(a, "ema", 0.0) > 0:  # the averaged weights start from the loaded ones
        ema = copy.deepcopy(net)
        if ck:
            ema.load_state_dict(ck["model"])
        ema.eval()

    def state():
        raw = {"raw_model": net.state_dict()} if ema is not None else {}
        return {"model": (ema or net).state_dict(), **raw, "optimizer": opt.state_dict(), "args": vars(a), "step": step,
                "epoch": epoch, "pos": pos, "elapsed": elapsed + time.time() - t0, "best": best,
                "edge_m": train.edge_m, "training_data": train.provenance()}

    stop = []
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.append(1))
    log_path = os.path.join(a.out, "log.csv")
    new_log = ck is None or not os.path.exists(log_path)
    logf = open(log_path, "w" if new_log else "a", newline="")
    log = csv.DictWriter(logf, LOG)
    if new_log:
        log.writeheader()
        with open(os.path.join(a.out, "args.json"), "w") as f:
            json.dump(vars(a), f, indent=1)
    t0 = time.time()
    t_ckpt = t_val = t0
    run = {"loss": [], "pose_mse": [], "vol_mse": [], "mirror": []}
    net.train()
    print(f"{a.profile} x{a.scale} {a.stage}: {len(train)} training samples, {len(val)} validation, "
          f"step {step}, epoch {epoch}", flush=True)
    if a.steps is not None and step >= a.steps:
        stop.append(1)
    while not stop:
        train.set_epoch(epoch)
        order = np.random.default_rng((a.seed, epoch)).permutation(len(train))
        for pos, (x, t, p) in batches(train, order, pos, a.batch):
            if a.stage == "encoder":
                q = net.encode(x)
                lp = F.mse_loss(q, p)
                lv = torch.zeros(())
                loss = lp
            else:
                q, v = net(x)
                lp, lv = F.mse_loss(q, p), F.mse_loss(v, t)
                loss = lv + a.lam * lp
            w = getattr(a, "mirror", 0.0)
            lm = mirror_hinge(q, p, getattr(a, "mirror_margin", 0.25)) if w > 0 else torch.zeros(())
            loss = loss + (a.lam if a.stage == "full" else 1.0) * w * lm
            for g in opt.param_groups:
                g["lr"] = lr_at(a, step) * g.get("mult", 1.0)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            if ema is not None:
                update_ema(ema, net, a.ema)
            step += 1
            for k, value in (("loss", loss), ("pose_mse", lp), ("vol_mse", lv), ("mirror", lm)):
                run[k].append(value.item())
            now = time.time()
            done = (now - t0 > a.minutes * 60) or (a.steps is not None and step >= a.steps) or bool(stop)
            row = None
            if done or now - t_val > a.val_minutes * 60:
                mpjpe, vmse, swp = validate(ema or net, val, a.stage, a.batch)
                if ema is not None:
                    ema.eval()
                row = {"val_mpjpe_mm": f"{mpjpe:.2f}", "val_vol_mse": f"{vmse:.6f}", "val_swapped": f"{swp:.4f}"}
                t_val = now
                score = vmse if getattr(a, "best", "mpjpe") == "vol" else mpjpe
                if score < best:
                    best = score
                    save(os.path.join(a.out, "best.pt"), state())
            if row is not None or step % a.log_every == 0:
                row = {**(row or {}), "step": step, "time_s": f"{elapsed + now - t0:.1f}", "epoch": epoch,
                       **{k: f"{np.mean(v):.6f}" for k, v in run.items()}}
                log.writerow(row)
                logf.flush()
                print(", ".join(f"{k} {v}" for k, v in row.items()), flush=True)
                run = {k: [] for k in run}
            if done or now - t_ckpt > a.ckpt_minutes * 60:
                save(last, state())
                t_ckpt = now
            if done:
                stop.append(1)
                break
        else:
            epoch, pos = epoch + 1, 0
    logf.close()
    return best


if __name__ == "__main__":
    main()
