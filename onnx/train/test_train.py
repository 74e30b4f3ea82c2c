"""A seconds-long check of the training code: `python onnx/train/test_train.py` (or pytest).

Makes a tiny data set with the `pvhpose synth` binary (target/release or target/debug; numpy
fakes if neither is built), pre-trains the rt encoder and trains rt x1 for a few steps each,
resumes, exports, and loads the export in onnxruntime. Skipped where torch is not installed.
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
try:
    import torch  # noqa: F401
    import torch.nn.functional as F
    import data
    import export
    import evaluate
    import lstm
    import train
except ImportError:
    torch = None


def synth(out, split, frames, seed, *extra):
    """Run `pvhpose synth`; False if the binary is not built."""
    for build in ("release", "debug"):
        exe = os.path.join(data.REPO, "target", build, "pvhpose")
        if os.path.exists(exe):
            subprocess.run([exe, "synth", "--rig", "ring8", "--split", split, "--frames", str(frames),
                            "--seed", str(seed), "--out", out, "--truth", "64", "--shard-size", "8", *extra],
                           check=True, capture_output=True, cwd=data.REPO)
            return True
    return False


def fake(out, split, frames, seed, native=False):
    """A numpy stand-in in the same layout: a ball at a random place, joints around its centre
    (with `native`, a softer-edged ball as the native PVH at 64^3)."""
    rng = np.random.default_rng(seed)
    c = rng.uniform(-0.4, 0.4, (frames, 3)).astype(np.float32)
    offsets = rng.uniform(-0.2, 0.2, (26, 3)).astype(np.float32)

    def ball(n, edge=0.05):
        x = (np.arange(n) + 0.5) / n * 2.2 - 1.1
        z, y, xx = np.meshgrid(x, x, x, indexing="ij")
        d = np.sqrt((xx[None] - c[:, 0, None, None, None]) ** 2 + (y[None] - c[:, 1, None, None, None]) ** 2
                    + (z[None] - c[:, 2, None, None, None]) ** 2)
        return (np.clip(0.3 + edge / 2 - d, 0, edge) / edge * 255).astype(np.uint8)

    d = os.path.join(out, "shard-00000")
    os.makedirs(d)
    np.save(os.path.join(d, "input.npy"), ball(32))

    def sparse(name, vol):
        t = vol.reshape(frames, -1)
        nz = [np.nonzero(r)[0].astype(np.uint32) for r in t]
        np.save(os.path.join(d, f"{name}_offsets.npy"), np.cumsum([0] + [len(i) for i in nz]).astype(np.int64))
        np.save(os.path.join(d, f"{name}_index.npy"), np.concatenate(nz))
        np.save(os.path.join(d, f"{name}_value.npy"), np.concatenate([r[i] for r, i in zip(t, nz)]))

    sparse("truth64", ball(64))
    if native:
        sparse("native64", ball(64, edge=0.15))
    np.save(os.path.join(d, "joints.npy"), c[:, None] + offsets[None])
    m = {"format": "pvhpose-synth", "version": 1, "input_res": 32, "edge_m": 2.2, "truth_res": [64],
         "shards": ["shard-00000"], "samples": frames, "split": split, "seed": seed,
         "rig": {"preset": "fake"}, "generator": "test_train.py fake", "native_res": [64] if native else []}
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump(m, f)


@unittest.skipIf(torch is None, "torch is not installed")
class TrainTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        t = cls.tmp.name
        cls.train_dir, cls.val_dir = os.path.join(t, "train"), os.path.join(t, "val")
        cls.seq_dir = os.path.join(t, "seq")
        if not (synth(cls.train_dir, "train", 16, 1) and synth(cls.val_dir, "validation", 8, 2)
                and synth(cls.seq_dir, "train", 16, 3, "--sequence", "8")):
            cls.seq_dir = None
            fake(cls.train_dir, "train", 16, 1)
            fake(cls.val_dir, "validation", 8, 2)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def run_train(self, out, *extra):
        common = ["--data", self.train_dir, "--val", self.val_dir, "--out", out, "--batch", "8",
                  "--limit", "8", "--log-every", "1", "--minutes", "5", "--val-samples", "8"]
        train.main(common + list(extra))
        with open(os.path.join(out, "log.csv")) as f:
            return [float(r.split(",")[3]) for r in f.read().splitlines()[1:]]

    def test_a_small_persons_box_scales_the_pose_target_and_the_lstm_unit(self):
        d = os.path.join(self.tmp.name, "zoomed")
        fake(d, "train", 6, 7)
        edges = np.array([2.2, 1.21, 1.76, 2.2, 1.5, 1.21], np.float32)
        np.save(os.path.join(d, "shard-00000", "box_edge.npy"), edges)
        ds = data.SynthSet([d])
        np.testing.assert_allclose(ds.zooms(), edges / 2.2, rtol=1e-6)
        for i in range(6):
            # The target is what the network must say for the engine's pose_scale * zoom.
            joints = np.array(ds.shards[0][0]["joints"][i])
            np.testing.assert_allclose(ds[i][2].numpy().reshape(26, 3) * 1.1 * edges[i] / 2.2, joints,
                                       rtol=1e-5, atol=1e-6)
        # Older shards, without box_edge.npy: the full box.
        os.remove(os.path.join(d, "shard-00000", "box_edge.npy"))
        np.testing.assert_array_equal(data.SynthSet([d]).zooms(), np.ones(6))
        # The LSTM's windows are in units of pose_scale times the newest frame's zoom.
        rng = np.random.default_rng(3)
        raw = rng.normal(0, 0.3, (6, 26, 3)).astype(np.float32)
        center = rng.normal(0, 1, (6, 3))
        zoom = edges / 2.2
        npz = os.path.join(self.tmp.name, "zoomed.npz")
        np.savez(npz, raw=raw, truth=raw, center=center, seq_len=3, pose_scale=1.1, zoom=zoom)
        x, y, _ = lstm.load_windows([npz])
        x0, _, zw = lstm.windows(raw, raw, center, 3)
        np.testing.assert_array_equal(zw, np.ones(6))
        np.testing.assert_allclose(x.numpy() * 1.1 * zoom[:, None, None], x0, rtol=1e-5, atol=1e-6)

        class Shift:  # an LSTM that moves the newest pose by 0.1 of its unit along x
            def run(self, _, feeds):
                p = feeds["poses"][:, -1].copy()
                p[:, 0::3] += 0.1
                return [p]

        sm = evaluate.lstm_smooth(Shift(), 1.1, raw, center, 3, zoom)
        np.testing.assert_allclose(sm[..., 0] - raw[..., 0], np.broadcast_to(0.11 * zoom[:, None], (6, 26)),
                                   atol=1e-5)

    def test_rotation_keeps_joints_on_the_body(self):
        ds = data.SynthSet([self.train_dir], out_res=64, limit=8)
        s, i = ds.index[0]
        vol = ds.truth(ds.shards[s][0], [64], i)
        j = np.array(ds.shards[s][0]["joints"][i]) / ds.pose_scale

        def on_body(v, u):
            x, y, z = np.clip(((u + 1) / 2 * 64).astype(int), 0, 63).T
            return v[z, y, x].mean()

        for k in range(1, 4):
            self.assertAlmostEqual(on_body(data.rot90_volume(vol, k), data.rotate_z(j, k * np.pi / 2)),
                                   on_body(vol, j), places=5)

    def test_native_target_reads_the_native_pvh(self):
        d = os.path.join(self.tmp.name, "native")
        if not synth(d, "validation", 8, 7, "--native", "64", "--native-scale", "0.25"):
            fake(d, "validation", 8, 7, native=True)
        with self.assertRaisesRegex(ValueError, "lacks 64"):
            data.SynthSet([self.val_dir], out_res=64, target="native")
        with self.assertRaises(ValueError):
            data.SynthSet([d], out_res=64, target="hull")
        body, hull = data.SynthSet([d], out_res=64), data.SynthSet([d], out_res=64, target="native")
        for i in range(len(hull)):
            x, t_body, _ = body[i]
            _, t_hull, _ = hull[i]
            self.assertGreater((t_hull - t_body).abs().max().item(), 0.1)  # another volume
            # the hull of the same views: pooled to 32^3 it overlaps the 32^3 input PVH
            pooled = F.avg_pool3d(t_hull[None], 2)[0] > 0.5
            inp = x > 0.5
            iou = (pooled & inp).sum().item() / max((pooled | inp).sum().item(), 1)
            self.assertGreater(iou, 0.7, f"sample {i}")
        out = os.path.join(self.tmp.name, "x2-native")
        train.main(["--data", d, "--val", d, "--out", out, "--batch", "4", "--scale", "2", "--target", "native",
                    "--best", "vol", "--steps", "2", "--val-samples", "4"])
        ck = torch.load(os.path.join(out, "best.pt"), map_location="cpu", weights_only=False)
        with open(os.path.join(out, "log.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertAlmostEqual(ck["best"], float(rows[-1]["val_vol_mse"]), places=5)  # best = val volume MSE
        path = os.path.join(self.tmp.name, "x2-native.onnx")
        export.main(["--ckpt", os.path.join(out, "best.pt"), "--out", path, "--samples", "1"])
        self.assertIn("native PVH", export.session(path).get_modelmeta().custom_metadata_map["pvhpose.volume_target"])

    def test_mirror_hinge_knows_the_two_labellings(self):
        torch.manual_seed(3)
        p = torch.randn(4, 78)
        swapped = train.swap_sides(p)
        # sided joints move, midline joints stay, and swapping twice is the pose
        moved = (swapped - p).reshape(4, 26, 3).abs().sum(dim=(0, 2)) > 0
        self.assertEqual(moved.nonzero().flatten().tolist(), train.SIDED)
        self.assertEqual(len(train.SIDED), 20)
        self.assertTrue(torch.equal(train.swap_sides(swapped), p))
        names = data.joint_names()
        self.assertEqual(names[train.MIRROR[names.index("l_wrist")]], "r_wrist")
        gap = train.joint_dist(p, swapped)
        m = 0.25
        # right way round: zero; the mirror image: (1 + m) gap; the average of the two: m gap
        self.assertEqual(train.mirror_hinge(p, p, m).item(), 0.0)
        self.assertAlmostEqual(train.mirror_hinge(swapped, p, m).item(), ((1 + m) * gap).mean().item(), places=5)
        mid = (p + swapped) / 2
        self.assertAlmostEqual(train.mirror_hinge(mid, p, m).item(), (m * gap).mean().item(), places=5)
        # its gradient at the average moves the pose towards the truth's labelling
        q = mid.clone().requires_grad_(True)
        train.mirror_hinge(q, p, m).backward()
        stepped = q.detach() - 0.1 * q.grad
        self.assertTrue(bool((train.joint_dist(stepped, p) < train.joint_dist(mid, p)).all()))
        # a run with the hinge logs it and the validation share of swapped poses
        out = os.path.join(self.tmp.name, "mirror")
        train.main(["--data", self.train_dir, "--val", self.val_dir, "--out", out, "--batch", "8", "--limit", "8",
                    "--steps", "2", "--log-every", "1", "--val-samples", "8", "--mirror", "1"])
        with open(os.path.join(out, "log.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertGreater(float(rows[0]["mirror"]), 0.0)
        self.assertTrue(0.0 <= float(rows[-1]["val_swapped"]) <= 1.0)

    def test_the_size_cue_starts_as_the_plain_model_and_reads_the_box_factor(self):
        import model as M
        d = os.path.join(self.tmp.name, "cued")
        fake(d, "train", 4, 8)
        edges = np.array([2.2, 1.21, 1.76, 2.2], np.float32)
        np.save(os.path.join(d, "shard-00000", "box_edge.npy"), edges)
        plain, cued = data.SynthSet([d]), data.SynthSet([d], size_cue=True)
        for i in range(4):
            x0, x1 = plain[i][0], cued[i][0]
            self.assertEqual(tuple(x1.shape), (2, 32, 32, 32))
            torch.testing.assert_close(x1[:1], x0)
            torch.testing.assert_close(x1[1], torch.full_like(x0[0], float(np.log(edges[i] / 2.2))))
            torch.testing.assert_close(cued[i][2], plain[i][2])
        # Its shifts start at zero: the plain model's function, whatever the cue.
        torch.manual_seed(2)
        base, net = M.build("rt", 1, tta=True), M.build("rt", 1, tta=True, size_cue=True)
        net.load_state_dict({**net.state_dict(), **base.state_dict()})
        base.eval(), net.eval()
        x = torch.stack([cued[i][0] for i in range(4)])
        with torch.no_grad():
            (q0, v0), (q1, v1) = base(x[:, :1]), net(x)
            torch.testing.assert_close(q1, q0, rtol=0, atol=1e-6)
            torch.testing.assert_close(v1, v0, rtol=0, atol=1e-6)
            # A moved shift moves the pose by the cue times it, not at all for the full box;
            # up only, as the 180-degree pass turns its x and y back and the mean cancels them
            # (a fixed sideways shift in the box is no property of a body).
            net.cue_pose.fill_(1.0)
            q2 = net.encode(x)
        want = np.log(edges / 2.2)[:, None] * np.tile([0.0, 0.0, 1.0], 26)
        np.testing.assert_allclose((q2 - q0).numpy(), want, rtol=1e-5, atol=1e-6)

    def test_the_size_cue_trains_at_its_rate_and_exports_for_every_backend(self):
        import onnx
        import model as M
        out = os.path.join(self.tmp.name, "cue")
        self.run_train(out, "--scale", "1", "--tta", "--size-cue", "--cue-lr-mult", "20", "--lr", "1e-4",
                       "--steps", "2")
        ck = torch.load(os.path.join(out, "last.pt"), map_location="cpu", weights_only=False)
        groups = ck["optimizer"]["param_groups"]
        self.assertEqual([g["mult"] for g in groups], [1.0, 20.0])
        self.assertEqual(len(groups[1]["params"]), 2)  # cue_hidden, cue_pose
        net = M.from_args(ck["args"])
        net.load_state_dict(ck["model"])
        with torch.no_grad():  # shifts large enough to matter, so the check below can fail
            net.cue_hidden.normal_()
            net.cue_pose.normal_()
        torch.save({**ck, "model": net.state_dict()}, os.path.join(out, "moved.pt"))
        path = os.path.join(self.tmp.name, "cue.onnx")
        export.main(["--ckpt", os.path.join(out, "moved.pt"), "--out", path, "--val", self.val_dir,
                     "--golden", os.path.join(self.tmp.name, "cue-golden")])
        m = onnx.load(path)
        meta = {p.key: p.value for p in m.metadata_props}
        self.assertEqual(meta["pvhpose.size_cue"], "ln_box_factor")
        dims = [d.dim_value for d in m.graph.input[0].type.tensor_type.shape.dim]
        self.assertEqual(dims, [1, 2, 32, 32, 32])
        # only ops the native executor plans (pvhpose-native's graph/nodes.rs); no Slice, no MatMul
        native = {"Constant", "Identity", "Reshape", "Flatten", "Squeeze", "Unsqueeze", "Concat", "Expand",
                  "Gather", "Relu", "Sigmoid", "Add", "Mul", "Gemm", "Transpose", "Conv"}
        self.assertLessEqual({n.op_type for n in m.graph.node}, native)
        golden = np.load(os.path.join(self.tmp.name, "cue-golden", "sample0_input.npy"))
        self.assertEqual(golden.shape, (1, 2, 32, 32, 32))
        sess = export.session(path)
        net.eval()
        for cue in (0.0, -0.4):
            x = torch.from_numpy(golden.copy())
            x[:, 1] = cue
            with torch.no_grad():
                want, vol = net(x)
            got, got_vol = sess.run(None, {"pvh": x.numpy()})
            np.testing.assert_allclose(got, want.numpy(), atol=1e-5)
            np.testing.assert_allclose(got_vol, vol.numpy(), atol=1e-5)
            if cue == 0.0:
                at_zero = got
        self.assertGreater(np.abs(got - at_zero).max(), 1e-3)  # the graph reads the cue
        # evaluate.py fills the channel from the box factor as the engine does
        import evaluate
        ev = evaluate.Model(path)
        pvh = golden[:, :1].copy()
        pose, _ = ev.run(pvh, np.exp(-0.4))
        np.testing.assert_allclose(pose.reshape(1, -1), got * ev.pose_scale, atol=1e-5)

    def test_init_gives_a_trained_decoder_a_newer_encoder_with_its_size_cue(self):
        # train.py --init-all OLD --init NEW: NEW's encoder, pose head and cue shifts, OLD's
        # decoder (how r9a's x4 took r8c's x2 encoder); a model without a cue leaves them at zero.
        import model as M
        t = self.tmp.name
        new = M.build("rt", 2, tta=True, size_cue=True)
        with torch.no_grad():
            new.cue_hidden.normal_()
            new.cue_pose.normal_()
        torch.save({"model": new.state_dict()}, os.path.join(t, "new.pt"))
        net = M.build("rt", 4, tta=True, c32=3, size_cue=True)
        before = {k: v.clone() for k, v in net.state_dict().items()}
        train.load_encoder(net, os.path.join(t, "new.pt"))
        got, want = net.state_dict(), new.state_dict()
        for k, v in got.items():
            if k.split(".")[0] in train.ENCODER_PARTS:
                self.assertTrue(torch.equal(v, want[k]), k)
            else:
                self.assertTrue(torch.equal(v, before[k]), k)
        self.assertTrue(torch.equal(net.cue_pose, new.cue_pose))
        plain = M.build("rt", 2, tta=True)
        torch.save({"model": plain.state_dict()}, os.path.join(t, "plain.pt"))
        net = M.build("rt", 4, tta=True, c32=3, size_cue=True)
        train.load_encoder(net, os.path.join(t, "plain.pt"))
        self.assertEqual(net.cue_pose.abs().max().item(), 0.0)
        # the encoder stage trains the cue's shifts too, at their own rate
        out = os.path.join(t, "enc-cue")
        self.run_train(out, "--stage", "encoder", "--size-cue", "--cue-lr-mult", "20", "--steps", "1")
        ck = torch.load(os.path.join(out, "last.pt"), map_location="cpu", weights_only=False)
        self.assertEqual([len(g["params"]) for g in ck["optimizer"]["param_groups"]][1:], [2])

    def test_residual_blocks_start_as_identity(self):
        import model as M
        torch.manual_seed(1)
        plain, deeper = M.build("rt", 1), M.build("rt", 1, enc_res=2)
        path = os.path.join(self.tmp.name, "plain.pt")
        torch.save({"model": plain.state_dict()}, path)
        train.load_encoder(deeper, path)
        plain.eval(), deeper.eval()
        x = torch.rand(2, 1, 32, 32, 32)
        with torch.no_grad():
            torch.testing.assert_close(deeper.encode(x), plain.encode(x), rtol=0, atol=1e-6)
        self.assertEqual(len(deeper.res8) + len(deeper.res4), 2)

    def test_prune_drops_a_dead_channel_exactly(self):
        import model as M
        import prune
        torch.manual_seed(3)
        net = M.build("rt", 4).eval()
        k = 1  # silence channel k at 32^3: its up-sampling group and d32's output k give zeros
        with torch.no_grad():
            for bn, idx in ((net.up32[1], slice(8 * k, 8 * k + 8)), (net.d32[1], slice(k, k + 1))):
                bn.weight[idx] = 0
                bn.bias[idx] = 0
        small = prune.drop_channel(net, k).eval()
        self.assertEqual((small.c32, small.up32[0].out_channels, small.head[0][0].in_channels), (3, 24, 3))
        x = torch.rand(1, 1, 32, 32, 32)
        with torch.no_grad():
            for a, b in zip(small(x), net(x)):
                torch.testing.assert_close(a, b, rtol=0, atol=1e-6)

    def test_tta_pose_is_the_mean_over_the_turned_pvh(self):
        import model as M
        torch.manual_seed(4)
        net = M.build("rt", 1).eval()
        x = torch.rand(1, 1, 32, 32, 32)
        with torch.no_grad():
            p0 = net.encode(x)
            p1 = net.encode(torch.flip(x, [3, 4])).reshape(-1, 3) * torch.tensor([-1.0, -1.0, 1.0])
            net.tta = True
            torch.testing.assert_close(net.encode(x), (p0 + p1.reshape(1, -1)) / 2, rtol=0, atol=1e-6)
            # the turned PVH's pose, turned back, is the same mean
            torch.testing.assert_close(net.encode(torch.flip(x, [3, 4])).reshape(-1, 3) * torch.tensor(
                [-1.0, -1.0, 1.0]), net.encode(x).reshape(-1, 3), rtol=0, atol=1e-6)

    def test_tta_training_is_kept_by_checkpoint_and_export(self):
        import model as M
        out = os.path.join(self.tmp.name, "tta")
        self.run_train(out, "--scale", "1", "--tta", "--steps", "2")
        ck = torch.load(os.path.join(out, "last.pt"), map_location="cpu", weights_only=False)
        net = M.from_args(ck["args"])
        net.load_state_dict(ck["model"])
        self.assertTrue(net.tta)
        path = os.path.join(self.tmp.name, "tta.onnx")
        export.main(["--ckpt", os.path.join(out, "last.pt"), "--out", path])  # no --tta: the checkpoint's
        sess = export.session(path)
        self.assertIn("pvhpose.tta", sess.get_modelmeta().custom_metadata_map)
        x = torch.rand(1, 1, 32, 32, 32)
        net.eval()
        with torch.no_grad():
            want = net.encode(x).numpy()
            net.tta = False
            one = net.encode(x).numpy()
        got = sess.run(None, {"pvh": x.numpy()})[0]
        np.testing.assert_allclose(got, want, atol=1e-5)
        self.assertGreater(np.abs(got - one).max(), 1e-4)  # the graph averages; one pass differs
        with self.assertRaises(ValueError):
            M.from_args({**ck["args"], "profile": "paper"})

    def test_soft_argmax_reads_the_heatmap_cells(self):
        import model as M
        c = M.heat_coords()
        n = M.HEAT_N
        # a peaked heatmap at cell (x 1, y 6, z 3) reads that cell's centre; two equal peaks
        # their midpoint; a flat one the box centre
        lg = torch.full((1, 2, n, n, n), -1e4)
        lg[0, 0, 3, 6, 1] = 0
        lg[0, 1, 0, 0, 0] = lg[0, 1, 7, 7, 7] = 0
        cell = lambda i: ((i + 0.5) / n * 2 - 1) * M.HEAT_SPAN
        p = M.soft_argmax(lg, c).reshape(2, 3)
        torch.testing.assert_close(p[0], torch.tensor([cell(1), cell(6), cell(3)]))
        torch.testing.assert_close(p[1], torch.zeros(3), atol=1e-6, rtol=0)
        torch.testing.assert_close(M.soft_argmax(torch.zeros(1, 1, n, n, n), c), torch.zeros(1, 3),
                                   atol=1e-6, rtol=0)
        self.assertAlmostEqual(float(c.max()), (1 - 1 / n) * M.HEAT_SPAN, places=6)  # outermost centre

    def test_heat_head_trains_from_a_fc_model_and_exports(self):
        import model as M
        torch.manual_seed(5)
        src, heat_out = os.path.join(self.tmp.name, "fc-src.pt"), os.path.join(self.tmp.name, "heat")
        torch.save({"model": M.build("rt", 1).state_dict()}, src)  # an FC model, as round 4's files
        self.run_train(heat_out, "--scale", "1", "--head", "heat", "--tta", "--init-all", src, "--steps", "1")
        ck = torch.load(os.path.join(heat_out, "last.pt"), map_location="cpu", weights_only=False)
        net = M.from_args(ck["args"])
        net.load_state_dict(ck["model"])
        self.assertEqual(net.head_kind, "heat")
        self.assertFalse(hasattr(net, "pose"))
        path = os.path.join(self.tmp.name, "heat.onnx")
        export.main(["--ckpt", os.path.join(heat_out, "last.pt"), "--out", path, "--samples", "1"])
        sess = export.session(path)
        x = torch.rand(1, 1, 32, 32, 32)
        net.eval()
        with torch.no_grad():
            want = net(x)
        got = sess.run(None, {"pvh": x.numpy()})
        np.testing.assert_allclose(got[0], want[0].numpy(), atol=1e-5)
        np.testing.assert_allclose(got[1], want[1].numpy(), atol=1e-5)
        # --fresh leaves the named head at its random start, the rest from --init-all
        fresh = M.build("rt", 1)
        hit, total = train.load_matching(fresh, src, ("pose",))
        full = M.build("rt", 1)
        self.assertEqual(train.load_matching(full, src)[0] - hit, sum(1 for k in full.state_dict() if k.startswith("pose.")))
        s = torch.load(src, map_location="cpu", weights_only=False)["model"]
        self.assertFalse(torch.equal(fresh.state_dict()["pose.1.weight"], s["pose.1.weight"]))
        self.assertTrue(torch.equal(fresh.state_dict()["encoder.c32.0.weight"], s["encoder.c32.0.weight"]))

    def test_ema_averages_and_resumes(self):
        import model as M
        torch.manual_seed(2)
        a, b = M.build("rt", 1), M.build("rt", 1)
        w_a, w_b = a.pose[1].weight.clone(), b.pose[1].weight.clone()
        train.update_ema(a, b, 0.25)
        torch.testing.assert_close(a.pose[1].weight, 0.25 * w_a + 0.75 * w_b)
        out = os.path.join(self.tmp.name, "ema")
        self.run_train(out, "--stage", "encoder", "--enc-res", "2", "--ema", "0.9", "--steps", "6",
                       "--lr", "1e-3", "--cosine-steps", "12")
        # resumed on a longer schedule: the last step's rate is the new schedule's, not the old
        losses = self.run_train(out, "--resume", "--steps", "10", "--cosine-steps", "40")
        self.assertEqual(len(losses), 10)
        ck = torch.load(os.path.join(out, "last.pt"), map_location="cpu", weights_only=False)
        self.assertEqual(ck["args"]["cosine_steps"], 40)
        want = 1e-3 * (0.05 + 0.95 * 0.5 * (1 + np.cos(np.pi * 9 / 40)))
        self.assertAlmostEqual(ck["optimizer"]["param_groups"][0]["lr"], want, places=12)
        key = "pose.1.weight"
        self.assertFalse(torch.equal(ck["model"][key], ck["raw_model"][key]))  # averaged != raw
        net = M.from_args(ck["args"])
        net.load_state_dict(ck["model"])
        self.assertEqual(net.enc_res, 2)

    def test_train_resume_export(self):
        t = self.tmp.name
        enc = self.run_train(os.path.join(t, "enc"), "--stage", "encoder", "--steps", "15")
        self.assertLess(np.mean(enc[-3:]), enc[0])
        full = os.path.join(t, "x1")
        self.run_train(full, "--scale", "1", "--init", os.path.join(t, "enc", "best.pt"), "--steps", "10")
        losses = self.run_train(full, "--resume", "--steps", "20")
        self.assertEqual(len(losses), 20)
        self.assertLess(np.mean(losses[-3:]), losses[0])

        path = os.path.join(t, "x1.onnx")
        golden = os.path.join(t, "golden")
        export.main(["--ckpt", os.path.join(full, "last.pt"), "--out", path, "--val", self.val_dir,
                     "--samples", "2", "--golden", golden])
        sess = export.session(path)
        meta = sess.get_modelmeta().custom_metadata_map
        self.assertEqual(meta["pvhpose.joints"].split(","), data.joint_names())
        self.assertEqual((meta["pvhpose.profile"], meta["pvhpose.scale"], meta["pvhpose.output_res"]),
                         ("rt", "1", "32"))
        self.assertAlmostEqual(float(meta["pvhpose.pose_scale_m"]), 1.1)
        self.assertEqual(json.loads(meta["pvhpose.training_data"])[0]["split"], "train")
        pose, vol = sess.run(None, {"pvh": np.load(os.path.join(golden, "sample0_input.npy"))})
        self.assertEqual(vol.shape, (1, 1, 32, 32, 32))
        np.testing.assert_allclose(pose, np.load(os.path.join(golden, "sample0_pose.npy")), atol=1e-5)

        if self.seq_dir is None:
            self.skipTest("the LSTM part needs the pvhpose binary (sequence data)")
        preds = os.path.join(t, "seq.npz")
        lstm.main(["predict", "--ckpt", os.path.join(full, "last.pt"), "--data", self.seq_dir, "--out", preds])
        z = np.load(preds)
        self.assertEqual((z["raw"].shape, int(z["seq_len"])), ((16, 26, 3), 8))
        self.assertEqual(z["zoom"].shape, (16,))  # each frame's box factor, from box_edge.npy
        x, y, _ = lstm.windows(z["raw"], z["truth"], z["center"], 8)
        np.testing.assert_array_equal(x[0, 0], x[0, 4])  # a track's start repeats its first pose
        shift = np.tile(z["raw"][8, 0] + z["center"][8] - z["raw"][9, 0] - z["center"][9], 26)
        np.testing.assert_allclose(x[9, :4], x[8, 1:] + shift, atol=1e-6)  # one frame on, re-centred
        run = os.path.join(t, "lstm")
        lstm.main(["train", "--train", preds, "--val", preds, "--out", run, "--epochs", "30", "--batch", "4",
                   "--hidden", "16"])
        with open(os.path.join(run, "log.json")) as f:
            log = json.load(f)
        self.assertLess(log[-1]["loss"], log[0]["loss"])
        onnx_path = os.path.join(t, "lstm.onnx")
        lstm.main(["export", "--ckpt", os.path.join(run, "best.pt"), "--out", onnx_path, "--val", preds,
                   "--golden", os.path.join(t, "golden-lstm")])
        sess = export.session(onnx_path)
        meta = sess.get_modelmeta().custom_metadata_map
        self.assertEqual((meta["pvhpose.profile"], meta["pvhpose.lookback"]), ("lstm", "5"))
        out = sess.run(None, {"poses": np.load(os.path.join(t, "golden-lstm", "sample0_poses.npy"))})[0]
        self.assertEqual(out.shape, (1, 78))


if __name__ == "__main__":
    unittest.main()
