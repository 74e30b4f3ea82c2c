"""Writes size-cue-toy.onnx: a tiny x1 "autoencoder" that carries the size cue
(`pvhpose.size_cue`), for tests/engine.rs. Its input is (1, 2, 32, 32, 32): the PVH, then the
cue channel. Every pose coordinate is the cue channel's value at voxel (0, 0, 0), and the volume
is the PVH channel, so a test reads back exactly what the engine fed. The graph uses the ops the
shipped graphs read the cue with (Gather, Unsqueeze, Gemm). The metadata is the shipped x1's,
with the cue and this file's stage.

    python tests/data/models/make_size_cue_toy.py   # from the repository root, with onnx installed
"""
import os

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..", "..")


def main():
    shipped = onnx.load(os.path.join(ROOT, "onnx", "pvhpose-x1.onnx"), load_external_data=False)
    meta = {p.key: p.value for p in shipped.metadata_props}
    meta.pop("pvhpose.tta", None)
    meta.update({
        "pvhpose.stage": "toy: pose = the cue channel, volume = the PVH channel",
        "pvhpose.size_cue": "ln_box_factor",
        "pvhpose.input_layout": "(1, 2, N, N, N) float32 [z][y][x]; channel 1: ln(box edge / edge_m)",
        "pvhpose.training_data": "[]",
        "pvhpose.git_commit": "none",
    })
    n = 32
    init = [
        numpy_helper.from_array(np.array(0, np.int64), "zero"),
        numpy_helper.from_array(np.array(1, np.int64), "one"),
        numpy_helper.from_array(np.array([1], np.int64), "axis1"),
        numpy_helper.from_array(np.ones((78, 1), np.float32), "w"),
        numpy_helper.from_array(np.zeros(78, np.float32), "b"),
    ]
    nodes = [
        helper.make_node("Gather", ["pvh", "one"], ["cue4"], axis=1),      # (1, 32, 32, 32)
        helper.make_node("Gather", ["cue4", "zero"], ["cue3"], axis=1),    # (1, 32, 32)
        helper.make_node("Gather", ["cue3", "zero"], ["cue2"], axis=1),    # (1, 32)
        helper.make_node("Gather", ["cue2", "zero"], ["cue1"], axis=1),    # (1,)
        helper.make_node("Unsqueeze", ["cue1", "axis1"], ["cue"]),         # (1, 1)
        helper.make_node("Gemm", ["cue", "w", "b"], ["pose"], transB=1),   # (1, 78)
        helper.make_node("Gather", ["pvh", "zero"], ["pvh0"], axis=1),     # (1, 32, 32, 32)
        helper.make_node("Unsqueeze", ["pvh0", "axis1"], ["volume"]),      # (1, 1, 32, 32, 32)
    ]
    graph = helper.make_graph(
        nodes, "size_cue_toy",
        [helper.make_tensor_value_info("pvh", TensorProto.FLOAT, [1, 2, n, n, n])],
        [helper.make_tensor_value_info("pose", TensorProto.FLOAT, [1, 78]),
         helper.make_tensor_value_info("volume", TensorProto.FLOAT, [1, 1, n, n, n])],
        init)
    m = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)], ir_version=8)
    for k, v in meta.items():
        m.metadata_props.add(key=k, value=v)
    onnx.checker.check_model(m, full_check=True)
    out = os.path.join(HERE, "size-cue-toy.onnx")
    onnx.save(m, out)
    print(f"wrote {out} ({os.path.getsize(out)} bytes)")


if __name__ == "__main__":
    main()
