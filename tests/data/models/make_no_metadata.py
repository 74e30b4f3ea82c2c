"""Writes no-metadata.onnx: a valid, tiny ONNX model (y = relu(x), x of shape (1, 4)) with no
`pvhpose.*` metadata, for the SDK's error tests (tests/backend_errors.rs): a real ONNX file that
is not a pvhpose model must be refused with a clear error.

    /tmp/trainvenv/bin/python tests/data/models/make_no_metadata.py
"""
import os

import onnx
from onnx import TensorProto, helper

x = helper.make_tensor_value_info("x", TensorProto.FLOAT, [1, 4])
y = helper.make_tensor_value_info("y", TensorProto.FLOAT, [1, 4])
graph = helper.make_graph([helper.make_node("Relu", ["x"], ["y"])], "relu", [x], [y])
model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)], producer_name="pvhpose-tests")
model.ir_version = 8
onnx.checker.check_model(model, full_check=True)
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "no-metadata.onnx")
onnx.save(model, out)
print(f"wrote {out} ({os.path.getsize(out)} bytes)")
