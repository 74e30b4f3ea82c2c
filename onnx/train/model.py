"""The dual-loss autoencoder (Trumble et al., ECCV 2018): 3D conv encoder, fully-connected
bottleneck whose 78-D layer is the pose, decoder to the up-scaled volume, two skip connections
that combine encoder and decoder activations by their mean.

`forward(x)` returns `(pose (B, 78), volume (B, 1, No, No, No))`; `encode(x)` only the pose.
The encoder is everything up to the pose layer (`encoder` and `pose` sub-modules), so a
pose-regression checkpoint initialises it by name.

Profiles:
- `rt`, the shipped real-time design: reads the 32^3 PVH directly; stride-2 convs to 4^3; FC
  64*4^3 -> 512 -> 78 (pose) -> 32*4^3; decoder up-samples by Conv3d + sub-voxel shuffle
  (ESPCN) at 4->8->16->32 and, for x2/x4, 32->64 and 64->128; skips at 8^3 and 16^3. The encoder
  is the same for every scale, so one pose pre-training initialises x1, x2 and x4. The decoder's
  width at 32^3 and above shrinks with the scale to keep each model under 0.5 G multiply-adds.
- `paper`, Table 1 as printed, for reference (see PaperAE).

Pose heads of the rt profile (`head`): `fc`, the paper's fully-connected bottleneck, or `heat`,
per-joint 3D heatmaps at 8^3 read by a soft-argmax (integral regression, Sun et al. 2018): the
expected position under each joint's softmax. Both give the 78-D pose the decoder reads.
"""
import torch
import torch.nn as nn
import torch.nn.functional as F

POSE_DIM = 78
OCCUPANCY_LOGIT = -4.0  # output bias at start: about 2 % occupancy (the truth's mean is about 1 %)


def conv_block(cin, cout, stride=1, bn=True, k=3):
    """Conv3d (same padding) + optional BatchNorm + ReLU."""
    layers = [nn.Conv3d(cin, cout, k, stride, k // 2, bias=not bn)]
    if bn:
        layers.append(nn.BatchNorm3d(cout))
    return nn.Sequential(*layers, nn.ReLU(inplace=True))


class Shuffle3d(nn.Module):
    """Sub-voxel shuffle: (B, C*s^3, D, H, W) -> (B, C, D*s, H*s, W*s). Channel c*s^3 + a*s^2
    + b*s + e goes to offset (a, b, e) in (z, y, x) of each s^3 block."""

    def __init__(self, s):
        super().__init__()
        self.s = s

    def forward(self, x):
        b, c, d, h, w = (int(v) for v in x.shape)
        s = self.s
        c //= s ** 3
        x = x.reshape(b, c, s, s, s, d, h, w).permute(0, 1, 5, 2, 6, 3, 7, 4)
        return x.reshape(b, c, d * s, h * s, w * s)


def up_block(cin, cout, bn=True, act=True):
    """x2 up-sampling: Conv3d to cout*8 channels at the low resolution, then shuffle."""
    layers = [nn.Conv3d(cin, cout * 8, 3, 1, 1, bias=not bn)]
    if bn:
        layers.append(nn.BatchNorm3d(cout * 8))
    if act:
        layers.append(nn.ReLU(inplace=True))
    return nn.Sequential(*layers, Shuffle3d(2))


# The soft-argmax grid spans this many half box edges: 10 % of training poses have a joint past
# the outermost voxel centre of the box itself (15/16), a few past its face (up to 1.1).
HEAT_SPAN = 1.25
HEAT_N = 8


def heat_coords(n=HEAT_N, span=HEAT_SPAN):
    """(3, n^3): the normalised (x, y, z) of each cell of a `[z][y][x]` heatmap, flattened."""
    c = ((torch.arange(n) + 0.5) / n * 2 - 1) * span
    z, y, x = torch.meshgrid(c, c, c, indexing="ij")
    return torch.stack([x.reshape(-1), y.reshape(-1), z.reshape(-1)])


def soft_argmax(logits, coords):
    """(B, J, n, n, n) heatmap logits -> (B, 3J) expected positions (softmax over each joint's
    cells), as Reshape, Softmax and Gemm."""
    b, j = logits.shape[0], logits.shape[1]
    p = torch.softmax(logits.reshape(b * j, -1), dim=-1)
    return F.linear(p, coords).reshape(b, j * 3)


# Decoder width at 32^3 per scale (and 2 channels at 64^3 for x2/x4): the multiply-add budget.
RT_C32 = {1: 8, 2: 6, 4: 4}


class ResBlock(nn.Module):
    """Two 3^3 convs with an identity shortcut; the second BatchNorm starts at zero, so a block
    added to a trained encoder leaves its function unchanged until training moves it."""

    def __init__(self, c, bn=True):
        super().__init__()
        self.body = nn.Sequential(*conv_block(c, c, 1, bn), nn.Conv3d(c, c, 3, 1, 1, bias=not bn),
                                  *([nn.BatchNorm3d(c)] if bn else []))
        last = self.body[-1]
        nn.init.zeros_(last.weight)
        nn.init.zeros_(last.bias)

    def forward(self, x):
        return F.relu(x + self.body(x))


def reversal(n):
    """The (n, n) anti-identity: `F.linear(x, reversal(n))` reverses x's last axis."""
    return torch.flip(torch.eye(n), [0])


def rot180_z(x, rev, zero):
    """A `[z][y][x]` volume batch turned 180 degrees about z (x and y reversed), as two Gemms with
    the anti-identity `rev` (and bias `zero`) and Transposes: ops every backend runs (torch.flip
    exports as Slice with negative steps, which the native backend does not)."""
    b, c, n = x.shape[0], x.shape[1], x.shape[-1]
    y = F.linear(x.reshape(-1, n), rev, zero).reshape(b, c, n, n, n).transpose(3, 4)
    return F.linear(y.reshape(-1, n), rev, zero).reshape(b, c, n, n, n).transpose(3, 4)


class RtAE(nn.Module):
    def __init__(self, scale, bn=True, enc_res=0, tta=False, c32=None, head="fc", size_cue=False):
        super().__init__()
        self.scale = scale
        # The size cue: the input's second channel holds ln(box factor) everywhere (the box's
        # edge over edge_m; `data.SynthSet(size_cue=True)`, the engine's `pvhpose.size_cue`),
        # which shifts the fc head's hidden layer and its pose, so that a child boxed to an
        # adult's size need not be read with an adult's proportions (nor an adult with a
        # child's). Both shifts start at zero. Under --tta the pose shift acts upwards only: the
        # turned pass's x and y come back negated and cancel. The channel is read with Gather
        # (select) and the shifts are Gemms, ops every backend runs; only the PVH is turned.
        self.size_cue = size_cue
        if size_cue:
            if head != "fc":
                raise ValueError("size_cue is for the fc head")
            self.cue_hidden = nn.Parameter(torch.zeros(512))
            self.cue_pose = nn.Parameter(torch.zeros(POSE_DIM))
            # zero biases, so that the shifts export as Gemm (a bias-free linear is a MatMul)
            self.register_buffer("cue_zero_h", torch.zeros(512), persistent=False)
            self.register_buffer("cue_zero_p", torch.zeros(POSE_DIM), persistent=False)
        self.head_kind = head
        self.enc_res = enc_res
        self.c32 = c32 = c32 or RT_C32[scale]
        # Test-time augmentation: the pose is the mean of the encoder on the PVH and on the PVH
        # turned 180 degrees about z (its pose turned back); the decoder reads that mean.
        self.tta = tta
        self.register_buffer("rot180_sign", torch.tensor([-1.0, -1.0, 1.0]).repeat(POSE_DIM // 3),
                             persistent=False)
        self.register_buffer("rev32", reversal(32), persistent=False)
        self.register_buffer("zero32", torch.zeros(32), persistent=False)
        self.encoder = nn.ModuleDict({
            "c32": conv_block(1, 8, 1, bn),         # 8 @ 32^3
            "c16a": conv_block(8, 16, 2, bn),       # 16 @ 16^3
            "c16b": conv_block(16, 16, 1, bn),      # 16 @ 16^3 -> skip
            "c8a": conv_block(16, 32, 2, bn),       # 32 @ 8^3
            "c8b": conv_block(32, 32, 1, bn),       # 32 @ 8^3 -> skip
            "c4a": conv_block(32, 64, 2, bn),       # 64 @ 4^3
            "c4b": conv_block(64, 64, 1, bn),       # 64 @ 4^3
        })
        # Optional extra encoder depth where it is cheap: one residual block at 8^3 (after the
        # skip is taken, 28 M multiply-adds) and the rest at 4^3 (14 M each).
        self.res8 = nn.Sequential(*[ResBlock(32, bn) for _ in range(min(enc_res, 1))])
        self.res4 = nn.Sequential(*[ResBlock(64, bn) for _ in range(max(enc_res - 1, 0))])
        if head == "fc":
            self.pose = nn.Sequential(nn.Flatten(), nn.Linear(64 * 64, 512), nn.ReLU(inplace=True),
                                      nn.Linear(512, POSE_DIM))
        elif head == "heat":  # 4^3 features up to 8^3, meaned with the 8^3 skip, 26 heatmaps
            self.heat = nn.ModuleDict({"up": up_block(64, 16, bn), "skip": conv_block(32, 16, 1, bn, k=1),
                                       "out": nn.Conv3d(16, POSE_DIM // 3, 3, 1, 1)})
            self.register_buffer("heat_coords", heat_coords(), persistent=False)
        else:
            raise ValueError(f"unknown pose head {head!r}")
        self.unpose = nn.Sequential(nn.Linear(POSE_DIM, 32 * 64), nn.ReLU(inplace=True))
        self.up8 = up_block(32, 32, bn)             # 32 @ 8^3, mean with skip
        self.d8 = conv_block(32, 32, 1, bn)
        self.up16 = up_block(32, 16, bn)            # 16 @ 16^3, mean with skip
        self.d16 = conv_block(16, 16, 1, bn)
        self.up32 = up_block(16, c32, bn)           # c32 @ 32^3
        self.d32 = conv_block(c32, c32, 1, bn)
        if scale == 1:
            self.head = nn.Conv3d(c32, 1, 3, 1, 1)
        elif scale == 2:
            self.head = nn.Sequential(up_block(c32, 2, bn), nn.Conv3d(2, 1, 3, 1, 1))
        else:
            self.head = nn.Sequential(up_block(c32, 2, bn), nn.Conv3d(2, 8, 3, 1, 1), Shuffle3d(2))
        nn.init.constant_([m for m in self.head.modules() if isinstance(m, nn.Conv3d)][-1].bias, OCCUPANCY_LOGIT)

    def split_cue(self, x):
        """(the PVH channel, the cue as (batch, 1) or None) of an input batch."""
        if not self.size_cue:
            return x, None
        cue = x.select(1, 1).select(1, 0).select(1, 0).select(1, 0).unsqueeze(1)
        return x.select(1, 0).unsqueeze(1), cue

    def features(self, x, cue=None):
        e = self.encoder
        x = e["c16b"](e["c16a"](e["c32"](x)))
        skip16 = x
        x = e["c8b"](e["c8a"](x))
        skip8 = x
        x = self.res4(e["c4b"](e["c4a"](self.res8(x))))
        return self.pose_of(x, skip8, cue), skip8, skip16

    def pose_of(self, x4, skip8, cue=None):
        if self.head_kind == "fc":
            if cue is None:
                return self.pose(x4)
            h = F.relu(self.pose[1](self.pose[0](x4)) + F.linear(cue, self.cue_hidden[:, None], self.cue_zero_h))
            return self.pose[3](h) + F.linear(cue, self.cue_pose[:, None], self.cue_zero_p)
        h = self.heat
        return soft_argmax(h["out"]((h["up"](x4) + h["skip"](skip8)) * 0.5), self.heat_coords)

    def mean_pose(self, x, pose, cue=None):
        if not self.tta:
            return pose
        return (pose + self.features(rot180_z(x, self.rev32, self.zero32), cue)[0] * self.rot180_sign) * 0.5

    def encode(self, x):
        x, cue = self.split_cue(x)
        return self.mean_pose(x, self.features(x, cue)[0], cue)

    def forward(self, x):
        x, cue = self.split_cue(x)
        pose, skip8, skip16 = self.features(x, cue)
        pose = self.mean_pose(x, pose, cue)
        y = self.unpose(pose).reshape(-1, 32, 4, 4, 4)
        y = self.d8((self.up8(y) + skip8) * 0.5)
        y = self.d16((self.up16(y) + skip16) * 0.5)
        y = self.d32(self.up32(y))
        return pose, torch.sigmoid(self.head(y))


# Table 1. Encoder: (channels, kernel) per conv, max-pool after the 4th; decoder likewise.
PAPER_E = {1: [(96, 5), (96, 5), (96, 3), (96, 3), (96, 3)],
           2: [(32, 5), (64, 5), (96, 3), (96, 3), (96, 3), (96, 3)],
           4: [(32, 5), (32, 5), (32, 3), (64, 3), (96, 3), (96, 3), (96, 3)]}
PAPER_D = {1: [(96, 3), (96, 3), (96, 3), (96, 3), (64, 5), (1, 5)],
           2: [(96, 3), (96, 3), (96, 3), (96, 3), (64, 3), (64, 3), (32, 5), (1, 5)],
           4: [(96, 3), (96, 3), (96, 3), (96, 3), (64, 3), (64, 3), (32, 3), (32, 3), (32, 5), (1, 5)]}
PAPER_UP_AFTER = {1: [2], 2: [2, 6], 4: [2, 6, 8]}  # decoder layers followed by x2 up-sampling


class PaperAE(nn.Module):
    """Table 1 read with 'valid' (unpadded) convolutions, the reading under which the printed
    numbers close: E_1 takes 32^3 to 8^3 (one max-pool), B is FC 1024-1024-78(J)-216 with
    216 = 1 x 6^3, and D_n's unpadded ConvTranspose3d layers (3^3: +2, 5^3: +4) plus one
    nearest x2 up-sampling per max-pool/scale step take 6^3 to exactly (32n)^3 (x1: 6-8-10-20-22-
    24-28-32). The input is the 32^3 PVH tricubic up-sampled to (32n)^3 outside the network, as in
    the paper. The two skips join the two largest resolutions where encoder and decoder
    activations have the same shape. Activations are not stated in the paper: ReLU, sigmoid out.
    """

    def __init__(self, scale):
        super().__init__()
        self.scale = scale
        n = 32 * scale
        enc, sizes, cin = [], [], 1
        for i, (c, k) in enumerate(PAPER_E[scale]):
            enc.append(nn.Sequential(nn.Conv3d(cin, c, k), nn.ReLU(inplace=True)))
            n -= k - 1
            if i == 3:
                enc[-1].append(nn.MaxPool3d(2))
                n //= 2
            sizes.append((c, n))
            cin = c
        self.encoder = nn.ModuleList(enc)
        self.pose = nn.Sequential(nn.Flatten(), nn.Linear(cin * n ** 3, 1024), nn.ReLU(inplace=True),
                                  nn.Linear(1024, 1024), nn.ReLU(inplace=True), nn.Linear(1024, POSE_DIM))
        self.unpose = nn.Sequential(nn.Linear(POSE_DIM, 216), nn.ReLU(inplace=True))
        dec, dsizes, cin, n = [], [], 1, 6
        layers = PAPER_D[scale]
        for i, (c, k) in enumerate(layers, 1):
            last = i == len(layers)
            dec.append(nn.Sequential(nn.ConvTranspose3d(cin, c, k), nn.Identity() if last else nn.ReLU(inplace=True)))
            n += k - 1
            if i in PAPER_UP_AFTER[scale]:
                dec[-1].append(nn.Upsample(scale_factor=2, mode="nearest"))
                n *= 2
            dsizes.append((c, n))
            cin = c
        assert n == 32 * scale, n
        nn.init.constant_(dec[-1][0].bias, OCCUPANCY_LOGIT)
        self.decoder = nn.ModuleList(dec)
        pairs = [(i, j) for i, a in enumerate(sizes) for j, b in enumerate(dsizes) if a == b]
        self.skips = dict(sorted(pairs, key=lambda p: -sizes[p[0]][1])[:2])  # encoder -> decoder layer

    def encode(self, x):
        for layer in self.encoder:
            x = layer(x)
        return self.pose(x)

    def forward(self, x):
        saved = {}
        for i, layer in enumerate(self.encoder):
            x = layer(x)
            if i in self.skips:
                saved[self.skips[i]] = x
        pose = self.pose(x)
        y = self.unpose(pose).reshape(-1, 1, 6, 6, 6)
        for j, layer in enumerate(self.decoder):
            y = layer(y)
            if j in saved:
                y = (y + saved[j]) * 0.5
        return pose, torch.sigmoid(y)


def build(profile, scale, bn=True, enc_res=0, c32=None, tta=False, head="fc", size_cue=False):
    if profile == "rt":
        return RtAE(scale, bn, enc_res, tta, c32=c32, head=head, size_cue=size_cue)
    if size_cue:
        raise ValueError("size_cue is for the rt profile")
    if head != "fc":
        raise ValueError("--head is for the rt profile")
    if profile == "paper":
        return PaperAE(scale)
    raise ValueError(f"unknown profile {profile!r}")


def from_args(a):
    """The network a train.py argument dict describes (older runs have no `enc_res`, `c32`, `tta`,
    `head`)."""
    if a.get("tta") and a["profile"] != "rt":
        raise ValueError("--tta is for the rt profile")
    return build(a["profile"], a["scale"], a["norm"] == "bn", a.get("enc_res", 0), a.get("c32"), bool(a.get("tta")),
                 a.get("head") or "fc", bool(a.get("size_cue")))


def input_scale(profile, scale):
    """How much the network's input is up-sampled from the 32^3 PVH."""
    return scale if profile == "paper" else 1


def fold_bn(model):
    """Fold every Conv3d + BatchNorm3d pair (eval statistics) into the conv, in place."""
    for m in model.modules():
        if isinstance(m, nn.Sequential):
            for i in range(len(m) - 1):
                if isinstance(m[i], nn.Conv3d) and isinstance(m[i + 1], nn.BatchNorm3d):
                    m[i] = nn.utils.fusion.fuse_conv_bn_eval(m[i], m[i + 1])
                    m[i + 1] = nn.Identity()
    return model
