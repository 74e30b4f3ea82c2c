#!/usr/bin/env python3
"""Convert the MakeHuman base mesh, its CMU-MotionBuilder rig and its macro targets
into the compact asset that `pvhpose_synth::makehuman` embeds.

Usage (Python 3 standard library only):

    python3 synth/tools/make_body_asset.py [SOURCE_DIR] [OUTPUT_DIR]

SOURCE_DIR defaults to /work/shared/data/body/makehuman (a copy of the MakeHuman
assets as MPFB2 ships them: 3dobjs/base.obj, mesh_metadata/, rigs/standard/,
targets/macrodetails/); OUTPUT_DIR defaults to synth/assets/makehuman next to this
script. It writes OUTPUT_DIR/body.bin; the run is deterministic.

What is derived
---------------
* Vertices: the `body` group of base.obj (vertices 0..13379, a closed 2-manifold:
  every edge is shared by exactly two faces, consistently oriented), converted from
  MakeHuman's decimetres, y up, facing +z to metres, z up by the proper rotation
  (x, y, z) -> (x, -z, y) (+90 degrees about x; the same frame as MPFB2/Blender):
  the subject's left is +x and the body faces -y.
* Triangles: each quad split along its shorter diagonal, keeping the orientation
  (counter-clockwise seen from outside, normals outward).
* Skinning: weights.cmu_mb.json, the 4 largest weights per vertex, renormalised.
* Bones: the 31 bones of rig.cmu_mb.json with their parents.
* Points: the rig joint points the Rust side needs (MakeHuman's "CUBE" strategy: the
  mean of a joint-cube helper group; "MEAN": the mean of listed vertices), e.g.
  `head-2` (the crown: 3 mm above the highest skin vertex on the default body) and
  `l-finger-3-4` (the middle fingertip, on the skin).
* Targets (MakeHuman's macro targets), each as a per-vertex delta quantised to
  0.1 mm (int16) and the matching delta of every point, for every gender and each of
  MakeHuman's four age anchors {age} = baby (1 year), child (10 years), young (25
  years), old (90 years):
    race-{female,male}-{age}: the mean of the african/asian/caucasian targets
        (MakeHuman's default race mix, 1/3 each);
    universal-{gender}-{age}-{min,average,max}muscle-{min,average,max}weight
        (all 72 combinations; the average/average ones are empty in MakeHuman);
    height-{gender}-{age}-{min,max}height and
    proportions-{gender}-{age}-{ideal,uncommon}proportions: the
        averagemuscle-averageweight variants only (MakeHuman keeps one per muscle x
        weight too, but they differ from the average one by 0.35 mm on average).
  A file MakeHuman does not ship is skipped (and listed on the console): MakeHuman
  has no baby proportions targets (`proportions/{gender}-baby-*`), so the asset has
  no `proportions-{gender}-baby-*` and a baby's shape ignores proportions, as in
  MakeHuman. Every other combination above is shipped; 108 targets in all.

Binary layout of body.bin (all little-endian; str = u8 length + UTF-8 bytes)
-----------------------------------------------------------------------------
    magic       8 bytes  b"PVHMHB\\x00\\x01"
    n_vertices  u32
    n_triangles u32
    n_bones     u32
    n_points    u32
    n_targets   u32
    delta_unit  f32      metres per quantisation step of a delta (1e-4)
    vertices    n_vertices x 3 f32       rest positions, metres
    triangles   n_triangles x 3 u16      vertex indices
    skin_bones  n_vertices x 4 u8        bone indices
    skin_weights n_vertices x 4 u16      weight * 65535 (0 for unused slots)
    bones       n_bones x { name str, parent u8 (255 = root) }
    points      n_points x { name str, position 3 f32 (metres) }
    targets     n_targets x {
                    name str,
                    kind u8: 0 sparse, 1 dense,
                    sparse: count u32, count x u16 vertex, count x 3 i16 delta
                    dense:  n_vertices x 3 i16 delta
                    points: n_points x 3 i16 delta
                }
    end         4 bytes  b"END\\n"
"""

import gzip
import itertools
import json
import os
import struct
import sys

MAGIC = b"PVHMHB\x00\x01"
UNIT = 1e-4  # metres per quantisation step (0.1 mm)
N_BODY = 13380  # vertices of the `body` group: 0..13379

# Rig joint points the Rust side uses: (asset name, MakeHuman joint cube group).
CUBES = [
    ("pelvis", "joint-pelvis"),
    ("spine-4", "joint-spine-4"),
    ("spine-2", "joint-spine-2"),
    ("spine-1", "joint-spine-1"),
    ("neck", "joint-neck"),
    ("head", "joint-head"),
    ("head-2", "joint-head-2"),
]
for _s in ("l", "r"):
    for _n in (
        "clavicle",
        "shoulder",
        "elbow",
        "hand",
        "hand-3",
        "finger-3-1",
        "finger-3-4",
        "upper-leg",
        "knee",
        "ankle",
        "toe-3-1",
    ):
        CUBES.append((f"{_s}-{_n}", f"joint-{_s}-{_n}"))


def to_zup(p):
    """MakeHuman decimetres, y up -> metres, z up: (x, y, z) -> (x, -z, y) / 10."""
    return (p[0] * 0.1, -p[2] * 0.1, p[1] * 0.1)


def read_obj(path):
    verts, faces, group = [], [], None
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                verts.append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith("g "):
                group = line.split()[1]
            elif line.startswith("f ") and group == "body":
                faces.append([int(t.split("/")[0]) - 1 for t in line.split()[1:]])
    return verts, faces


def read_target(path):
    out = {}
    with gzip.open(path, "rt") as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            p = line.split()
            out[int(p[0])] = (float(p[1]), float(p[2]), float(p[3]))
    return out


def expand(ranges):
    return [i for a, b in ranges for i in range(a, b + 1)]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    src = sys.argv[1] if len(sys.argv) > 1 else "/work/shared/data/body/makehuman"
    dst = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "..", "assets", "makehuman")
    os.makedirs(dst, exist_ok=True)

    verts_mh, faces = read_obj(os.path.join(src, "3dobjs", "base.obj"))
    assert len(verts_mh) == 19158, len(verts_mh)
    assert all(0 <= i < N_BODY for f in faces for i in f)
    assert all(len(f) == 4 for f in faces)

    # Closedness check: every directed edge appears once and its reverse once.
    directed = {}
    for f in faces:
        for k in range(4):
            e = (f[k], f[(k + 1) % 4])
            directed[e] = directed.get(e, 0) + 1
    assert all(c == 1 for c in directed.values()), "non-manifold edge"
    assert all((b, a) in directed for (a, b) in directed), "open boundary"

    groups = json.load(open(os.path.join(src, "mesh_metadata", "basemesh_vertex_groups.json")))
    rig = json.load(open(os.path.join(src, "rigs", "standard", "rig.cmu_mb.json")))
    weights = json.load(open(os.path.join(src, "rigs", "standard", "weights.cmu_mb.json")))["weights"]
    tdir = os.path.join(src, "targets", "macrodetails")

    # Points: name -> list of source vertex indices whose mean it is.
    point_defs = [(name, expand(groups[cube])) for name, cube in CUBES]
    neck_mid = rig["Neck1"]["head"]["vertex_indices"]
    point_defs.append(("neck-mid", list(neck_mid)))

    # Targets, in MakeHuman decimetres, y up (converted at write time).
    genders, ages = ("female", "male"), ("young", "old", "child", "baby")
    muscles = ("minmuscle", "averagemuscle", "maxmuscle")
    wts = ("minweight", "averageweight", "maxweight")
    targets = []  # (name, {vertex: delta})
    skipped = []  # source files MakeHuman does not ship

    def shipped(path):
        if os.path.exists(path):
            return True
        skipped.append(os.path.relpath(path, tdir))
        return False

    for g, a in itertools.product(genders, ages):
        races = [os.path.join(tdir, f"{r}-{g}-{a}.target.gz") for r in ("african", "asian", "caucasian")]
        if not all([shipped(p) for p in races]):
            continue
        acc = {}
        for path in races:
            for i, d in read_target(path).items():
                s = acc.get(i, (0.0, 0.0, 0.0))
                acc[i] = (s[0] + d[0] / 3, s[1] + d[1] / 3, s[2] + d[2] / 3)
        targets.append((f"race-{g}-{a}", acc))
    for g, a, m, w in itertools.product(genders, ages, muscles, wts):
        name = f"universal-{g}-{a}-{m}-{w}"
        path = os.path.join(tdir, name + ".target.gz")
        if shipped(path):
            targets.append((name, read_target(path)))
    for g, a, h in itertools.product(genders, ages, ("minheight", "maxheight")):
        path = os.path.join(tdir, "height", f"{g}-{a}-averagemuscle-averageweight-{h}.target.gz")
        if shipped(path):
            targets.append((f"height-{g}-{a}-{h}", read_target(path)))
    for g, a, p in itertools.product(genders, ages, ("idealproportions", "uncommonproportions")):
        path = os.path.join(tdir, "proportions", f"{g}-{a}-averagemuscle-averageweight-{p}.target.gz")
        if shipped(path):
            targets.append((f"proportions-{g}-{a}-{p}", read_target(path)))
    for path in skipped:
        print(f"not shipped by MakeHuman, skipped: {path}")

    # MakeHuman's default human (base + the default race mix, gender 0.5, young), whose
    # joints rig.cmu_mb.json lists: a check of the joint model.
    default = [list(v) for v in verts_mh]
    for name, t in targets:
        if name.startswith("race-") and name.endswith("-young"):
            for i, d in t.items():
                for k in range(3):
                    default[i][k] += 0.5 * d[k]
    dz = [to_zup(v) for v in default]

    def mean_of(vs, idx):
        return tuple(sum(vs[i][k] for i in idx) / len(idx) for k in range(3))

    # Check the joint model against the rig's own default positions.
    worst = 0.0
    for bone in rig.values():
        for end in ("head", "tail"):
            e = bone[end]
            idx = expand(groups[e["cube_name"]]) if "cube_name" in e else e["vertex_indices"]
            p = mean_of(dz, idx)
            worst = max(worst, max(abs(x - y) for x, y in zip(p, e["default_position"])))
    print(f"rig joints vs default_position: max |error| {worst * 1000:.2f} mm")

    # Triangles: split each quad along its shorter diagonal (in the base mesh).
    verts = [to_zup(v) for v in verts_mh[:N_BODY]]

    def d2(i, j):
        return sum((verts[i][k] - verts[j][k]) ** 2 for k in range(3))

    tris = []
    for a, b, c, d in faces:
        if d2(a, c) <= d2(b, d):
            tris += [(a, b, c), (a, c, d)]
        else:
            tris += [(a, b, d), (b, c, d)]

    # Bones and skinning.
    bone_names = sorted(rig.keys())
    # Order bones so that parents come first.
    ordered = []
    while len(ordered) < len(bone_names):
        for b in bone_names:
            if b not in ordered and (rig[b]["parent"] == "" or rig[b]["parent"] in ordered):
                ordered.append(b)
    bone_index = {b: i for i, b in enumerate(ordered)}
    per_vertex = [[] for _ in range(N_BODY)]
    for b, lst in weights.items():
        for v, w in lst:
            if v < N_BODY and w > 0:
                per_vertex[v].append((w, bone_index[b]))
    skin_b, skin_w = [], []
    for v in range(N_BODY):
        top = sorted(per_vertex[v], key=lambda t: (-t[0], t[1]))[:4]
        assert top, f"vertex {v} has no weight"
        s = sum(w for w, _ in top)
        q = [round(w / s * 65535) for w, _ in top]
        bones = [b for _, b in top]
        while len(q) < 4:
            q.append(0)
            bones.append(0)
        skin_b.append(bones)
        skin_w.append(q)

    # Write.
    out = bytearray()

    def put_str(s):
        b = s.encode()
        out.extend(struct.pack("<B", len(b)))
        out.extend(b)

    out += MAGIC
    out += struct.pack("<5If", N_BODY, len(tris), len(ordered), len(point_defs), len(targets), UNIT)
    for v in verts:
        out += struct.pack("<3f", *v)
    for t in tris:
        out += struct.pack("<3H", *t)
    for bs in skin_b:
        out += struct.pack("<4B", *bs)
    for ws in skin_w:
        out += struct.pack("<4H", *ws)
    for b in ordered:
        put_str(b)
        p = rig[b]["parent"]
        out += struct.pack("<B", 255 if p == "" else bone_index[p])
    for name, idx in point_defs:
        put_str(name)
        out += struct.pack("<3f", *to_zup(mean_of(verts_mh, idx)))

    def quant(d):
        q = [round(x / UNIT) for x in to_zup(d)]
        assert all(-32768 <= x <= 32767 for x in q), d
        return q

    n_sparse = n_dense = 0
    for name, t in targets:
        put_str(name)
        body = {i: quant(d) for i, d in t.items() if i < N_BODY}
        body = {i: q for i, q in body.items() if any(q)}
        if len(body) * 8 < N_BODY * 6:
            n_sparse += 1
            out += struct.pack("<BI", 0, len(body))
            keys = sorted(body)
            out += struct.pack(f"<{len(keys)}H", *keys)
            for i in keys:
                out += struct.pack("<3h", *body[i])
        else:
            n_dense += 1
            out += struct.pack("<B", 1)
            for i in range(N_BODY):
                out += struct.pack("<3h", *body.get(i, (0, 0, 0)))
        for _, idx in point_defs:
            d = tuple(sum(t.get(i, (0.0, 0.0, 0.0))[k] for i in idx) / len(idx) for k in range(3))
            out += struct.pack("<3h", *quant(d))
    out += b"END\n"

    path = os.path.join(dst, "body.bin")
    with open(path, "wb") as f:
        f.write(out)
    print(
        f"wrote {path}: {len(out)} bytes, {N_BODY} vertices, {len(tris)} triangles, "
        f"{len(ordered)} bones, {len(point_defs)} points, {len(targets)} targets "
        f"({n_sparse} sparse, {n_dense} dense)"
    )


if __name__ == "__main__":
    main()
