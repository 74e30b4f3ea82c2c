"""Write a TotalCapture-format `calibration.cal` for a known 8-camera ring, and
`expected.json` with what a correct loader must give: camera centres and the pixels
of a few world points, computed here independently of pvhpose (pure Python).

The format (as TotalCapture's `calibration.cal`): a header `num_cameras
distortion_order`, then per camera the image bounds `min_row max_row min_col max_col`,
`fx fy cx cy`, the radial distortion term(s), the 3x3 world-to-camera rotation (3 rows)
and the translation `tx ty tz`. This file is in metres with +y up.

Run: python3 make_calibration.py  (writes the two files beside it)
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    n = math.sqrt(sum(x * x for x in a))
    return [x / n for x in a]


def look_at(eye, target, up):
    z = norm(sub(target, eye))
    x = norm(cross(z, up))
    y = cross(z, x)
    R = [x, y, z]
    t = [-sum(R[i][j] * eye[j] for j in range(3)) for i in range(3)]
    return R, t


def project(R, t, fx, fy, cx, cy, k1, X):
    c = [sum(R[i][j] * X[j] for j in range(3)) + t[i] for i in range(3)]
    x, y = c[0] / c[2], c[1] / c[2]
    r2 = x * x + y * y
    s = 1 + k1 * r2
    return [fx * x * s + cx, fy * y * s + cy]


def main():
    up = [0.0, 1.0, 0.0]
    target = [0.0, 1.0, 0.0]
    points = [[0.0, 1.0, 0.0], [0.3, 1.6, -0.2], [-0.4, 0.1, 0.5]]
    lines = ["8 1"]
    expected = {"unit": "m", "up": "+y", "cameras": []}
    for i in range(8):
        a = 2 * math.pi * i / 8 + 0.1
        eye = [4.5 * math.cos(a), 2.3 + 0.05 * i, 4.5 * math.sin(a)]
        R, t = look_at(eye, target, up)
        fx, fy = 1500.0 + 10 * i, 1498.5 + 10 * i
        cx, cy = 959.5 + i, 539.5 - i
        k1 = -0.12 + 0.01 * i
        lines.append("0 1079 0 1919")
        lines.append(f"{fx!r} {fy!r} {cx!r} {cy!r}")
        lines.append(f"{k1!r}")
        for row in R:
            lines.append(" ".join(repr(v) for v in row))
        lines.append(" ".join(repr(v) for v in t))
        expected["cameras"].append(
            {
                "name": f"cam{i + 1}",
                "center": eye,
                "width": 1920,
                "height": 1080,
                "points": points,
                "pixels": [project(R, t, fx, fy, cx, cy, k1, X) for X in points],
            }
        )
    with open(os.path.join(HERE, "calibration.cal"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(HERE, "expected.json"), "w") as f:
        json.dump(expected, f, indent=1)


if __name__ == "__main__":
    main()
