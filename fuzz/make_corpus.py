"""Seeds fuzz/corpus/<target>/ from the project's own test files and the shipped models.

Run from the repository root with a Python that has `onnx` and `numpy` (PyPI):
    python3 fuzz/make_corpus.py
The seeds are kept small (a fuzzer mutates every byte of each input each run):
- calibration: the Panoptic, TotalCapture and pvhpose-JSON files of tests/data (and a
  two-camera pvhpose JSON written here);
- bvh / deepmimic: tests/data/mocap's files cut to their first frames;
- image: a Panoptic JPEG cut to 96x54 (ffmpeg), and tiny PNG, PGM and PPM mattes written here;
- model: a tiny autoencoder with the shipped x1's metadata, inputs and outputs (25 KB,
  runs on the native executor), and the shipped x1's and LSTM's graphs without weights;
- capi: a few byte strings (the harness decodes any input as calls).
"""
import json, os, struct, zlib, shutil
import numpy as np
import onnx
from onnx import helper, numpy_helper, TensorProto

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "fuzz", "corpus")
DATA = os.path.join(ROOT, "tests", "data")


def put(target, name, data):
    d = os.path.join(OUT, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def cut_bvh(text, frames):
    head, motion = text.split("MOTION", 1)
    lines = motion.strip().splitlines()
    body = [l for l in lines[2:] if l.strip()][:frames]
    return head + "MOTION\nFrames: %d\n%s\n%s\n" % (len(body), lines[1], "\n".join(body))


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    # Calibration.
    put("calibration", "panoptic.json", open(os.path.join(DATA, "panoptic/calibration_150821_dance1_hd.json")).read())
    put("calibration", "totalcapture.cal", open(os.path.join(DATA, "totalcapture/calibration.cal")).read())
    rig = {"format": "pvhpose-rig", "version": 1, "unit": "m", "up": "+z",
           "capture_volume": {"min": [-2, -2, 0], "max": [2, 2, 2.5]},
           "cameras": [{"name": "c%d" % k, "width": 640, "height": 480,
                        "K": [[500, 0, 319.5], [0, 500, 239.5], [0, 0, 1]],
                        "dist": [-0.1, 0.01, 0, 0, 0],
                        "R": [[1, 0, 0], [0, 0, -1], [0, 1, 0]] if k == 0 else [[-1, 0, 0], [0, 0, -1], [0, -1, 0]],
                        "t": [0, 1, 4]} for k in range(2)]}
    put("calibration", "pvhpose.json", json.dumps(rig, indent=1))
    # Motion.
    mocap = os.path.join(DATA, "mocap")
    for f in sorted(os.listdir(mocap)):
        p = os.path.join(mocap, f)
        if f.endswith(".bvh"):
            put("bvh", f, cut_bvh(open(p).read(), 3))
    walk = json.load(open(os.path.join(mocap, "deepmimic_humanoid3d_walk.txt")))
    walk["Frames"] = walk["Frames"][:3]
    put("deepmimic", "walk3.txt", json.dumps(walk))
    put("deepmimic", "character.txt", open(os.path.join(mocap, "deepmimic_humanoid3d_character.txt")).read())
    # Images.
    # A real Panoptic frame, cut to 96x54 by ffmpeg (a full HD frame would make every run
    # of the fuzzer a 2-megapixel decode).
    import subprocess, tempfile
    with tempfile.TemporaryDirectory() as t:
        small = os.path.join(t, "small.jpg")
        subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-i", os.path.join(DATA, "panoptic/hd_00_00_frame0.jpg"),
                        "-vf", "scale=96:54", small], check=True)
        put("image", "panoptic-96x54.jpg", open(small, "rb").read())
    w, h = 16, 12
    pix = bytes(255 if (x - 8) ** 2 + (y - 6) ** 2 < 16 else 0 for y in range(h) for x in range(w))
    raw = b"".join(b"\x00" + pix[y * w:(y + 1) * w] for y in range(h))
    chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) + \
        chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
    put("image", "matte.png", png)
    put("image", "matte.pgm", b"P5\n%d %d\n255\n" % (w, h) + pix)
    put("image", "frame.ppm", b"P6\n%d %d\n255\n" % (w, h) + bytes(v for p in pix for v in (p, p // 2, 255 - p)))
    # Models.
    x1 = onnx.load(os.path.join(ROOT, "onnx", "pvhpose-x1.onnx"))
    rng = np.random.default_rng(0)
    w_vol = numpy_helper.from_array((rng.normal(size=(1, 1, 3, 3, 3)) * 0.3).astype(np.float32), "w_vol")
    b_vol = numpy_helper.from_array(np.zeros(1, np.float32), "b_vol")
    w_enc = numpy_helper.from_array((rng.normal(size=(1, 1, 4, 4, 4)) * 0.1).astype(np.float32), "w_enc")
    w_enc2 = numpy_helper.from_array((rng.normal(size=(1, 1, 2, 2, 2)) * 0.3).astype(np.float32), "w_enc2")
    w_fc = numpy_helper.from_array((rng.normal(size=(78, 64)) * 0.1).astype(np.float32), "w_fc")
    b_fc = numpy_helper.from_array(np.zeros(78, np.float32), "b_fc")
    nodes = [
        helper.make_node("Conv", ["pvh", "w_vol", "b_vol"], ["v0"], kernel_shape=[3, 3, 3], pads=[1] * 6),
        helper.make_node("Sigmoid", ["v0"], ["volume"]),
        helper.make_node("Conv", ["pvh", "w_enc"], ["e00"], kernel_shape=[4, 4, 4], strides=[4, 4, 4]),
        helper.make_node("Relu", ["e00"], ["e01"]),
        helper.make_node("Conv", ["e01", "w_enc2"], ["e0"], kernel_shape=[2, 2, 2], strides=[2, 2, 2]),
        helper.make_node("Relu", ["e0"], ["e1"]),
        helper.make_node("Flatten", ["e1"], ["e2"], axis=1),
        helper.make_node("Gemm", ["e2", "w_fc", "b_fc"], ["pose"], transB=1),
    ]
    g = helper.make_graph(nodes, "tiny", [helper.make_tensor_value_info("pvh", TensorProto.FLOAT, [1, 1, 32, 32, 32])],
                          [helper.make_tensor_value_info("pose", TensorProto.FLOAT, [1, 78]),
                           helper.make_tensor_value_info("volume", TensorProto.FLOAT, [1, 1, 32, 32, 32])],
                          [w_vol, b_vol, w_enc, w_enc2, w_fc, b_fc])
    tiny = helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)], ir_version=8)
    for p in x1.metadata_props:
        tiny.metadata_props.append(p)
    onnx.checker.check_model(tiny)
    put("model", "tiny-x1.onnx", tiny.SerializeToString())
    for name in ["x1", "lstm"]:
        m = onnx.load(os.path.join(ROOT, "onnx", "pvhpose-%s.onnx" % name))
        del m.graph.initializer[:]
        put("model", "%s-no-weights.onnx" % name, m.SerializeToString())
    # C ABI call sequences.
    for i, seq in enumerate([b"\x02\x03" * 8, bytes(range(256)), b"\x00\x01\x02\x03\x04\x05\x06\x07" * 4]):
        put("capi", "seq%d" % i, seq)


if __name__ == "__main__":
    main()
