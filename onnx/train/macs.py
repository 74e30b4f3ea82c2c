"""Multiply-adds and parameters of exported ONNX graphs, from onnx.shape_inference shapes.

    python onnx/train/macs.py onnx/pvhpose-x1.onnx onnx/pvhpose-x2.onnx ... [--budget]

Counts Conv, ConvTranspose, Gemm and MatMul (everything else is a small fraction: activations,
shuffles, means). With `--budget`, exits non-zero if a model has more than 0.5 G multiply-adds
or its file is over 16 MB (the rt profile's budget).
"""
import argparse
import os
import sys

import numpy as np
import onnx

MAX_MACS = 0.5e9
MAX_BYTES = 16 * 2 ** 20


def shapes(model):
    """Every named tensor's shape (graph inputs, outputs, intermediates, initializers)."""
    g = onnx.shape_inference.infer_shapes(model).graph
    out = {}
    for v in list(g.input) + list(g.output) + list(g.value_info):
        out[v.name] = [d.dim_value for d in v.type.tensor_type.shape.dim]
    for t in g.initializer:
        out[t.name] = list(t.dims)
    return out


def count(path):
    """(rows [(op, count, macs)], total macs, parameters) of one .onnx file."""
    model = onnx.load(path, load_external_data=False)
    s = shapes(model)
    per_op = {}
    for n in model.graph.node:
        if n.op_type == "Conv":  # W (Cout, Cin/g, k...): each output element reads Cin/g * k^3
            macs = np.prod(s[n.output[0]]) * np.prod(s[n.input[1]][1:])
        elif n.op_type == "ConvTranspose":  # W (Cin, Cout/g, k...): each input element writes Cout/g * k^3
            macs = np.prod(s[n.input[0]]) * np.prod(s[n.input[1]][1:])
        elif n.op_type in ("Gemm", "MatMul"):
            a = s[n.input[0]]
            k = a[0] if n.op_type == "Gemm" and any(x.name == "transA" and x.i for x in n.attribute) else a[-1]
            macs = np.prod(s[n.output[0]]) * k
        else:
            continue
        if macs <= 0:
            raise ValueError(f"{path}: no inferred shape at {n.op_type} node {n.name!r}")
        c, m = per_op.get(n.op_type, (0, 0))
        per_op[n.op_type] = (c + 1, m + int(macs))
    # Parameters: initializers, plus graph inputs other than the first when exported without weights.
    params = sum(int(np.prod(t.dims)) for t in model.graph.initializer)
    inits = {t.name for t in model.graph.initializer}
    params += sum(int(np.prod(s[v.name])) for v in model.graph.input[1:] if v.name not in inits)
    rows = sorted(((op, c, m) for op, (c, m) in per_op.items()), key=lambda r: -r[2])
    return rows, sum(m for _, _, m in rows), params


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("models", nargs="+")
    ap.add_argument("--budget", action="store_true", help="fail if over 0.5 G multiply-adds or 16 MB")
    a = ap.parse_args(argv)
    print(f"| model | multiply-adds (G) | parameters (M) | file (MB) | by op (G) |")
    print("|---|---|---|---|---|")
    over = []
    for path in a.models:
        rows, total, params = count(path)
        size = os.path.getsize(path)
        ops = ", ".join(f"{op} x{c}: {m / 1e9:.3f}" for op, c, m in rows)
        print(f"| {os.path.basename(path)} | {total / 1e9:.3f} | {params / 1e6:.2f} | {size / 2 ** 20:.1f} | {ops} |")
        if total > MAX_MACS or size > MAX_BYTES:
            over.append(path)
    if a.budget and over:
        print("over budget (0.5 G multiply-adds, 16 MB):", ", ".join(over))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
